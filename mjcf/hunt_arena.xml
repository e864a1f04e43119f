<mujoco model="crazyflie_swarm">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81" collision="predefined"/>
  <size nconmax="100" njmax="500"/>
  <visual><global offwidth="1280" offheight="720"/></visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" width="256" height="256" rgb1="0.55 0.7 0.9" rgb2="0.15 0.2 0.3"/>
    <texture name="grid" type="2d" builtin="checker" width="256" height="256" rgb1="0.25 0.27 0.3" rgb2="0.32 0.34 0.37"/>
    <material name="grid" texture="grid" texrepeat="10 10"/>
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 5" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="10 10 0.1" material="grid" contype="1" conaffinity="1"/>
    <body name="cf0" pos="1.47369759 0.6230693477 0.015" quat="1 0 0 0">
      <freejoint name="cf0_root"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="1.657171e-05 1.6655602e-05 2.9261652e-05 8.30806e-07 7.18277e-07 1.800197e-06"/>
      <geom name="cf0_collision" type="box" size="0.05 0.05 0.015" rgba="1 1 1 0" group="3" mass="0" contype="1" conaffinity="1" friction="0.8 0.005 0.0001"/>
      <geom name="cf0_board" type="box" size="0.015 0.015 0.002" pos="0 0 0.002" rgba="0.15 0.15 0.15 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_battery" type="box" size="0.013 0.009 0.0035" pos="0 0 -0.0045" rgba="0.8 0.8 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_arm1" type="capsule" size="0.0025" fromto="0 0 0 0.03252691193 -0.03252691193 0" rgba="0.7 0.1 0.1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_motor1" type="cylinder" size="0.0045 0.008" pos="0.03252691193 -0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_prop1" type="cylinder" size="0.0231348 0.0005" pos="0.03252691193 -0.03252691193 0.009" rgba="0.1 0.1 0.1 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_arm2" type="capsule" size="0.0025" fromto="0 0 0 -0.03252691193 -0.03252691193 0" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_motor2" type="cylinder" size="0.0045 0.008" pos="-0.03252691193 -0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_prop2" type="cylinder" size="0.0231348 0.0005" pos="-0.03252691193 -0.03252691193 0.009" rgba="0.9 0.9 0.9 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_arm3" type="capsule" size="0.0025" fromto="0 0 0 -0.03252691193 0.03252691193 0" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_motor3" type="cylinder" size="0.0045 0.008" pos="-0.03252691193 0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_prop3" type="cylinder" size="0.0231348 0.0005" pos="-0.03252691193 0.03252691193 0.009" rgba="0.1 0.1 0.1 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_arm4" type="capsule" size="0.0025" fromto="0 0 0 0.03252691193 0.03252691193 0" rgba="0.7 0.1 0.1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_motor4" type="cylinder" size="0.0045 0.008" pos="0.03252691193 0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_prop4" type="cylinder" size="0.0231348 0.0005" pos="0.03252691193 0.03252691193 0.009" rgba="0.9 0.9 0.9 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led0" type="sphere" size="0.0028" pos="0.02032534972 0.008419035512 0.006" rgba="0.1 0.3 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led1" type="sphere" size="0.0028" pos="0.008419035512 0.02032534972 0.006" rgba="0.1 0.3 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led2" type="sphere" size="0.0028" pos="-0.008419035512 0.02032534972 0.006" rgba="0.1 0.3 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led3" type="sphere" size="0.0028" pos="-0.02032534972 0.008419035512 0.006" rgba="0.1 0.3 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led4" type="sphere" size="0.0028" pos="-0.02032534972 -0.008419035512 0.006" rgba="0.1 0.3 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led5" type="sphere" size="0.0028" pos="-0.008419035512 -0.02032534972 0.006" rgba="0.1 0.3 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led6" type="sphere" size="0.0028" pos="0.008419035512 -0.02032534972 0.006" rgba="0.1 0.3 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led7" type="sphere" size="0.0028" pos="0.02032534972 -0.008419035512 0.006" rgba="0.1 0.3 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="cf0_m1" pos="0.03252691193 -0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf0_m2" pos="-0.03252691193 -0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf0_m3" pos="-0.03252691193 0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf0_m4" pos="0.03252691193 0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf0_imu" pos="0 0 0" size="0.003" group="4"/>
    </body>
    <body name="cf1" pos="-0.6230693477 1.47369759 0.015" quat="1 0 0 0">
      <freejoint name="cf1_root"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="1.657171e-05 1.6655602e-05 2.9261652e-05 8.30806e-07 7.18277e-07 1.800197e-06"/>
      <geom name="cf1_collision" type="box" size="0.05 0.05 0.015" rgba="1 1 1 0" group="3" mass="0" contype="1" conaffinity="1" friction="0.8 0.005 0.0001"/>
      <geom name="cf1_board" type="box" size="0.015 0.015 0.002" pos="0 0 0.002" rgba="0.15 0.15 0.15 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_battery" type="box" size="0.013 0.009 0.0035" pos="0 0 -0.0045" rgba="0.8 0.8 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_arm1" type="capsule" size="0.0025" fromto="0 0 0 0.03252691193 -0.03252691193 0" rgba="0.7 0.1 0.1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_motor1" type="cylinder" size="0.0045 0.008" pos="0.03252691193 -0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_prop1" type="cylinder" size="0.0231348 0.0005" pos="0.03252691193 -0.03252691193 0.009" rgba="0.1 0.1 0.1 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_arm2" type="capsule" size="0.0025" fromto="0 0 0 -0.03252691193 -0.03252691193 0" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_motor2" type="cylinder" size="0.0045 0.008" pos="-0.03252691193 -0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_prop2" type="cylinder" size="0.0231348 0.0005" pos="-0.03252691193 -0.03252691193 0.009" rgba="0.9 0.9 0.9 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_arm3" type="capsule" size="0.0025" fromto="0 0 0 -0.03252691193 0.03252691193 0" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_motor3" type="cylinder" size="0.0045 0.008" pos="-0.03252691193 0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_prop3" type="cylinder" size="0.0231348 0.0005" pos="-0.03252691193 0.03252691193 0.009" rgba="0.1 0.1 0.1 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_arm4" type="capsule" size="0.0025" fromto="0 0 0 0.03252691193 0.03252691193 0" rgba="0.7 0.1 0.1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_motor4" type="cylinder" size="0.0045 0.008" pos="0.03252691193 0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_prop4" type="cylinder" size="0.0231348 0.0005" pos="0.03252691193 0.03252691193 0.009" rgba="0.9 0.9 0.9 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_led0" type="sphere" size="0.0028" pos="0.02032534972 0.008419035512 0.006" rgba="0.1 0.5 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_led1" type="sphere" size="0.0028" pos="0.008419035512 0.02032534972 0.006" rgba="0.1 0.5 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_led2" type="sphere" size="0.0028" pos="-0.008419035512 0.02032534972 0.006" rgba="0.1 0.5 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_led3" type="sphere" size="0.0028" pos="-0.02032534972 0.008419035512 0.006" rgba="0.1 0.5 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_led4" type="sphere" size="0.0028" pos="-0.02032534972 -0.008419035512 0.006" rgba="0.1 0.5 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_led5" type="sphere" size="0.0028" pos="-0.008419035512 -0.02032534972 0.006" rgba="0.1 0.5 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_led6" type="sphere" size="0.0028" pos="0.008419035512 -0.02032534972 0.006" rgba="0.1 0.5 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf1_led7" type="sphere" size="0.0028" pos="0.02032534972 -0.008419035512 0.006" rgba="0.1 0.5 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="cf1_m1" pos="0.03252691193 -0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf1_m2" pos="-0.03252691193 -0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf1_m3" pos="-0.03252691193 0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf1_m4" pos="0.03252691193 0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf1_imu" pos="0 0 0" size="0.003" group="4"/>
    </body>
    <body name="cf2" pos="-1.47369759 -0.6230693477 0.015" quat="1 0 0 0">
      <freejoint name="cf2_root"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="1.657171e-05 1.6655602e-05 2.9261652e-05 8.30806e-07 7.18277e-07 1.800197e-06"/>
      <geom name="cf2_collision" type="box" size="0.05 0.05 0.015" rgba="1 1 1 0" group="3" mass="0" contype="1" conaffinity="1" friction="0.8 0.005 0.0001"/>
      <geom name="cf2_board" type="box" size="0.015 0.015 0.002" pos="0 0 0.002" rgba="0.15 0.15 0.15 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_battery" type="box" size="0.013 0.009 0.0035" pos="0 0 -0.0045" rgba="0.8 0.8 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_arm1" type="capsule" size="0.0025" fromto="0 0 0 0.03252691193 -0.03252691193 0" rgba="0.7 0.1 0.1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_motor1" type="cylinder" size="0.0045 0.008" pos="0.03252691193 -0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_prop1" type="cylinder" size="0.0231348 0.0005" pos="0.03252691193 -0.03252691193 0.009" rgba="0.1 0.1 0.1 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_arm2" type="capsule" size="0.0025" fromto="0 0 0 -0.03252691193 -0.03252691193 0" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_motor2" type="cylinder" size="0.0045 0.008" pos="-0.03252691193 -0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_prop2" type="cylinder" size="0.0231348 0.0005" pos="-0.03252691193 -0.03252691193 0.009" rgba="0.9 0.9 0.9 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_arm3" type="capsule" size="0.0025" fromto="0 0 0 -0.03252691193 0.03252691193 0" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_motor3" type="cylinder" size="0.0045 0.008" pos="-0.03252691193 0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_prop3" type="cylinder" size="0.0231348 0.0005" pos="-0.03252691193 0.03252691193 0.009" rgba="0.1 0.1 0.1 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_arm4" type="capsule" size="0.0025" fromto="0 0 0 0.03252691193 0.03252691193 0" rgba="0.7 0.1 0.1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_motor4" type="cylinder" size="0.0045 0.008" pos="0.03252691193 0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_prop4" type="cylinder" size="0.0231348 0.0005" pos="0.03252691193 0.03252691193 0.009" rgba="0.9 0.9 0.9 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_led0" type="sphere" size="0.0028" pos="0.02032534972 0.008419035512 0.006" rgba="0.1 0.7 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_led1" type="sphere" size="0.0028" pos="0.008419035512 0.02032534972 0.006" rgba="0.1 0.7 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_led2" type="sphere" size="0.0028" pos="-0.008419035512 0.02032534972 0.006" rgba="0.1 0.7 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_led3" type="sphere" size="0.0028" pos="-0.02032534972 0.008419035512 0.006" rgba="0.1 0.7 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_led4" type="sphere" size="0.0028" pos="-0.02032534972 -0.008419035512 0.006" rgba="0.1 0.7 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_led5" type="sphere" size="0.0028" pos="-0.008419035512 -0.02032534972 0.006" rgba="0.1 0.7 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_led6" type="sphere" size="0.0028" pos="0.008419035512 -0.02032534972 0.006" rgba="0.1 0.7 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf2_led7" type="sphere" size="0.0028" pos="0.02032534972 -0.008419035512 0.006" rgba="0.1 0.7 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="cf2_m1" pos="0.03252691193 -0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf2_m2" pos="-0.03252691193 -0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf2_m3" pos="-0.03252691193 0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf2_m4" pos="0.03252691193 0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf2_imu" pos="0 0 0" size="0.003" group="4"/>
    </body>
    <body name="cf3" pos="0.6230693477 -1.47369759 0.015" quat="1 0 0 0">
      <freejoint name="cf3_root"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="1.657171e-05 1.6655602e-05 2.9261652e-05 8.30806e-07 7.18277e-07 1.800197e-06"/>
      <geom name="cf3_collision" type="box" size="0.05 0.05 0.015" rgba="1 1 1 0" group="3" mass="0" contype="1" conaffinity="1" friction="0.8 0.005 0.0001"/>
      <geom name="cf3_board" type="box" size="0.015 0.015 0.002" pos="0 0 0.002" rgba="0.15 0.15 0.15 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_battery" type="box" size="0.013 0.009 0.0035" pos="0 0 -0.0045" rgba="0.8 0.8 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_arm1" type="capsule" size="0.0025" fromto="0 0 0 0.03252691193 -0.03252691193 0" rgba="0.7 0.1 0.1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_motor1" type="cylinder" size="0.0045 0.008" pos="0.03252691193 -0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_prop1" type="cylinder" size="0.0231348 0.0005" pos="0.03252691193 -0.03252691193 0.009" rgba="0.1 0.1 0.1 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_arm2" type="capsule" size="0.0025" fromto="0 0 0 -0.03252691193 -0.03252691193 0" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_motor2" type="cylinder" size="0.0045 0.008" pos="-0.03252691193 -0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_prop2" type="cylinder" size="0.0231348 0.0005" pos="-0.03252691193 -0.03252691193 0.009" rgba="0.9 0.9 0.9 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_arm3" type="capsule" size="0.0025" fromto="0 0 0 -0.03252691193 0.03252691193 0" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_motor3" type="cylinder" size="0.0045 0.008" pos="-0.03252691193 0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_prop3" type="cylinder" size="0.0231348 0.0005" pos="-0.03252691193 0.03252691193 0.009" rgba="0.1 0.1 0.1 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_arm4" type="capsule" size="0.0025" fromto="0 0 0 0.03252691193 0.03252691193 0" rgba="0.7 0.1 0.1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_motor4" type="cylinder" size="0.0045 0.008" pos="0.03252691193 0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_prop4" type="cylinder" size="0.0231348 0.0005" pos="0.03252691193 0.03252691193 0.009" rgba="0.9 0.9 0.9 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_led0" type="sphere" size="0.0028" pos="0.02032534972 0.008419035512 0.006" rgba="0.1 0.9 0.4 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_led1" type="sphere" size="0.0028" pos="0.008419035512 0.02032534972 0.006" rgba="0.1 0.9 0.4 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_led2" type="sphere" size="0.0028" pos="-0.008419035512 0.02032534972 0.006" rgba="0.1 0.9 0.4 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_led3" type="sphere" size="0.0028" pos="-0.02032534972 0.008419035512 0.006" rgba="0.1 0.9 0.4 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_led4" type="sphere" size="0.0028" pos="-0.02032534972 -0.008419035512 0.006" rgba="0.1 0.9 0.4 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_led5" type="sphere" size="0.0028" pos="-0.008419035512 -0.02032534972 0.006" rgba="0.1 0.9 0.4 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_led6" type="sphere" size="0.0028" pos="0.008419035512 -0.02032534972 0.006" rgba="0.1 0.9 0.4 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf3_led7" type="sphere" size="0.0028" pos="0.02032534972 -0.008419035512 0.006" rgba="0.1 0.9 0.4 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="cf3_m1" pos="0.03252691193 -0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf3_m2" pos="-0.03252691193 -0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf3_m3" pos="-0.03252691193 0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf3_m4" pos="0.03252691193 0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf3_imu" pos="0 0 0" size="0.003" group="4"/>
    </body>
    <body name="cf4" pos="0 0 0.015" quat="1 0 0 0">
      <freejoint name="cf4_root"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="1.657171e-05 1.6655602e-05 2.9261652e-05 8.30806e-07 7.18277e-07 1.800197e-06"/>
      <geom name="cf4_collision" type="box" size="0.05 0.05 0.015" rgba="1 1 1 0" group="3" mass="0" contype="1" conaffinity="1" friction="0.8 0.005 0.0001"/>
      <geom name="cf4_board" type="box" size="0.015 0.015 0.002" pos="0 0 0.002" rgba="0.15 0.15 0.15 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_battery" type="box" size="0.013 0.009 0.0035" pos="0 0 -0.0045" rgba="0.8 0.8 0.8 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_arm1" type="capsule" size="0.0025" fromto="0 0 0 0.03252691193 -0.03252691193 0" rgba="0.7 0.1 0.1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_motor1" type="cylinder" size="0.0045 0.008" pos="0.03252691193 -0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_prop1" type="cylinder" size="0.0231348 0.0005" pos="0.03252691193 -0.03252691193 0.009" rgba="0.1 0.1 0.1 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_arm2" type="capsule" size="0.0025" fromto="0 0 0 -0.03252691193 -0.03252691193 0" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_motor2" type="cylinder" size="0.0045 0.008" pos="-0.03252691193 -0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_prop2" type="cylinder" size="0.0231348 0.0005" pos="-0.03252691193 -0.03252691193 0.009" rgba="0.9 0.9 0.9 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_arm3" type="capsule" size="0.0025" fromto="0 0 0 -0.03252691193 0.03252691193 0" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_motor3" type="cylinder" size="0.0045 0.008" pos="-0.03252691193 0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_prop3" type="cylinder" size="0.0231348 0.0005" pos="-0.03252691193 0.03252691193 0.009" rgba="0.1 0.1 0.1 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_arm4" type="capsule" size="0.0025" fromto="0 0 0 0.03252691193 0.03252691193 0" rgba="0.7 0.1 0.1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_motor4" type="cylinder" size="0.0045 0.008" pos="0.03252691193 0.03252691193 0" rgba="0.6 0.6 0.6 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_prop4" type="cylinder" size="0.0231348 0.0005" pos="0.03252691193 0.03252691193 0.009" rgba="0.9 0.9 0.9 0.45" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_led0" type="sphere" size="0.0028" pos="0.02032534972 0.008419035512 0.006" rgba="1 0.05 0.05 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_led1" type="sphere" size="0.0028" pos="0.008419035512 0.02032534972 0.006" rgba="1 0.05 0.05 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_led2" type="sphere" size="0.0028" pos="-0.008419035512 0.02032534972 0.006" rgba="1 0.05 0.05 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_led3" type="sphere" size="0.0028" pos="-0.02032534972 0.008419035512 0.006" rgba="1 0.05 0.05 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_led4" type="sphere" size="0.0028" pos="-0.02032534972 -0.008419035512 0.006" rgba="1 0.05 0.05 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_led5" type="sphere" size="0.0028" pos="-0.008419035512 -0.02032534972 0.006" rgba="1 0.05 0.05 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_led6" type="sphere" size="0.0028" pos="0.008419035512 -0.02032534972 0.006" rgba="1 0.05 0.05 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf4_led7" type="sphere" size="0.0028" pos="0.02032534972 -0.008419035512 0.006" rgba="1 0.05 0.05 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="cf4_m1" pos="0.03252691193 -0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf4_m2" pos="-0.03252691193 -0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf4_m3" pos="-0.03252691193 0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf4_m4" pos="0.03252691193 0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf4_imu" pos="0 0 0" size="0.003" group="4"/>
    </body>
  </worldbody>
  <contact>
    <pair geom1="floor" geom2="cf0_collision" condim="3" friction="1 1 0.005 0.0001 0.0001"/>
    <pair geom1="floor" geom2="cf1_collision" condim="3" friction="1 1 0.005 0.0001 0.0001"/>
    <pair geom1="floor" geom2="cf2_collision" condim="3" friction="1 1 0.005 0.0001 0.0001"/>
    <pair geom1="floor" geom2="cf3_collision" condim="3" friction="1 1 0.005 0.0001 0.0001"/>
    <pair geom1="floor" geom2="cf4_collision" condim="3" friction="1 1 0.005 0.0001 0.0001"/>
    <pair geom1="cf0_collision" geom2="cf1_collision" condim="3" friction="0.8 0.8 0.005 0.0001 0.0001"/>
    <pair geom1="cf0_collision" geom2="cf2_collision" condim="3" friction="0.8 0.8 0.005 0.0001 0.0001"/>
    <pair geom1="cf0_collision" geom2="cf3_collision" condim="3" friction="0.8 0.8 0.005 0.0001 0.0001"/>
    <pair geom1="cf0_collision" geom2="cf4_collision" condim="3" friction="0.8 0.8 0.005 0.0001 0.0001"/>
    <pair geom1="cf1_collision" geom2="cf2_collision" condim="3" friction="0.8 0.8 0.005 0.0001 0.0001"/>
    <pair geom1="cf1_collision" geom2="cf3_collision" condim="3" friction="0.8 0.8 0.005 0.0001 0.0001"/>
    <pair geom1="cf1_collision" geom2="cf4_collision" condim="3" friction="0.8 0.8 0.005 0.0001 0.0001"/>
    <pair geom1="cf2_collision" geom2="cf3_collision" condim="3" friction="0.8 0.8 0.005 0.0001 0.0001"/>
    <pair geom1="cf2_collision" geom2="cf4_collision" condim="3" friction="0.8 0.8 0.005 0.0001 0.0001"/>
    <pair geom1="cf3_collision" geom2="cf4_collision" condim="3" friction="0.8 0.8 0.005 0.0001 0.0001"/>
  </contact>
  <actuator>
  </actuator>
  <sensor>
    <gyro name="cf0_gyro" site="cf0_imu"/>
    <framequat name="cf0_quat" objtype="site" objname="cf0_imu"/>
    <framepos name="cf0_pos" objtype="site" objname="cf0_imu"/>
    <gyro name="cf1_gyro" site="cf1_imu"/>
    <framequat name="cf1_quat" objtype="site" objname="cf1_imu"/>
    <framepos name="cf1_pos" objtype="site" objname="cf1_imu"/>
    <gyro name="cf2_gyro" site="cf2_imu"/>
    <framequat name="cf2_quat" objtype="site" objname="cf2_imu"/>
    <framepos name="cf2_pos" objtype="site" objname="cf2_imu"/>
    <gyro name="cf3_gyro" site="cf3_imu"/>
    <framequat name="cf3_quat" objtype="site" objname="cf3_imu"/>
    <framepos name="cf3_pos" objtype="site" objname="cf3_imu"/>
    <gyro name="cf4_gyro" site="cf4_imu"/>
    <framequat name="cf4_quat" objtype="site" objname="cf4_imu"/>
    <framepos name="cf4_pos" objtype="site" objname="cf4_imu"/>
  </sensor>
</mujoco>
