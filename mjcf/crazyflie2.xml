<mujoco model="crazyflie_swarm">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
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
    <body name="cf0" pos="0 0 1" quat="1 0 0 0">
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
      <geom name="cf0_led0" type="sphere" size="0.0028" pos="0.02032534972 0.008419035512 0.006" rgba="0 0.52 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led1" type="sphere" size="0.0028" pos="0.008419035512 0.02032534972 0.006" rgba="0 0.52 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led2" type="sphere" size="0.0028" pos="-0.008419035512 0.02032534972 0.006" rgba="0 0.52 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led3" type="sphere" size="0.0028" pos="-0.02032534972 0.008419035512 0.006" rgba="0 0.52 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led4" type="sphere" size="0.0028" pos="-0.02032534972 -0.008419035512 0.006" rgba="0 0.52 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led5" type="sphere" size="0.0028" pos="-0.008419035512 -0.02032534972 0.006" rgba="0 0.52 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led6" type="sphere" size="0.0028" pos="0.008419035512 -0.02032534972 0.006" rgba="0 0.52 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="cf0_led7" type="sphere" size="0.0028" pos="0.02032534972 -0.008419035512 0.006" rgba="0 0.52 1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="cf0_m1" pos="0.03252691193 -0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf0_m2" pos="-0.03252691193 -0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf0_m3" pos="-0.03252691193 0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf0_m4" pos="0.03252691193 0.03252691193 0.009" size="0.002" group="4"/>
      <site name="cf0_imu" pos="0 0 0" size="0.003" group="4"/>
    </body>
  </worldbody>
  <actuator>
    <general name="cf0_m1" site="cf0_m1" dyntype="filter" dynprm="0.072" gaintype="fixed" gainprm="1" biastype="none" ctrllimited="true" ctrlrange="0 0.15971474101436375" gear="0 0 1 0 0 -0.005964552"/>
    <general name="cf0_m2" site="cf0_m2" dyntype="filter" dynprm="0.072" gaintype="fixed" gainprm="1" biastype="none" ctrllimited="true" ctrlrange="0 0.15971474101436375" gear="0 0 1 0 0 0.005964552"/>
    <general name="cf0_m3" site="cf0_m3" dyntype="filter" dynprm="0.072" gaintype="fixed" gainprm="1" biastype="none" ctrllimited="true" ctrlrange="0 0.15971474101436375" gear="0 0 1 0 0 -0.005964552"/>
    <general name="cf0_m4" site="cf0_m4" dyntype="filter" dynprm="0.072" gaintype="fixed" gainprm="1" biastype="none" ctrllimited="true" ctrlrange="0 0.15971474101436375" gear="0 0 1 0 0 0.005964552"/>
  </actuator>
  <sensor>
    <gyro name="cf0_gyro" site="cf0_imu"/>
    <accelerometer name="cf0_acc" site="cf0_imu"/>
    <framequat name="cf0_quat" objtype="site" objname="cf0_imu"/>
    <framepos name="cf0_pos" objtype="site" objname="cf0_imu"/>
  </sensor>
</mujoco>
