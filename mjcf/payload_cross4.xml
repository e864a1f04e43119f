<mujoco model="payload_cross">
  <compiler angle="radian"/>
  <option timestep="0.0001" integrator="Euler" gravity="0 0 -9.81"/>
  <visual><global offwidth="1280" offheight="960"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".85 .85 .85" rgb2=".7 .7 .7" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="10 10"/>
  </asset>
  <worldbody>
    <light pos="0 0 12" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="12 12 0.1" material="grid" contype="0" conaffinity="0"/>
    <body name="target" mocap="true" pos="2 2 2">
      <geom type="sphere" size="0.12" rgba="0.1 0.8 0.1 0.5" contype="0" conaffinity="0"/>
    </body>
    <body name="wind_arrow" mocap="true" pos="0 0 3">
      <geom type="capsule" fromto="0 0 0 1 0 0" size="0.03" rgba="0.2 0.4 1 0.8" contype="0" conaffinity="0"/>
      <geom type="sphere" pos="1 0 0" size="0.07" rgba="0.2 0.4 1 0.8" contype="0" conaffinity="0"/>
    </body>
    <body name="frame" pos="0 0 1">
      <freejoint name="frame"/>
      <inertial pos="0 0 0" mass="9.6999999999999993" fullinertia="11.300306666666666 11.300306666666666 22.583946666666666 0 0 0"/>
      <geom type="box" pos="-0 -0 -0" size="0.20000000000000001 0.20000000000000001 0.10000000000000001" rgba="0.8 0.55 0.2 1" contype="0" conaffinity="0"/>
      <geom type="capsule" fromto="-0 -0 -0 -1.25 -1.25 0" size="0.025" rgba="0.5 0.5 0.55 1" contype="0" conaffinity="0"/>
      <geom type="capsule" fromto="-0 -0 -0 1.25 -1.25 0" size="0.025" rgba="0.5 0.5 0.55 1" contype="0" conaffinity="0"/>
      <geom type="capsule" fromto="-0 -0 -0 1.25 1.25 0" size="0.025" rgba="0.5 0.5 0.55 1" contype="0" conaffinity="0"/>
      <geom type="capsule" fromto="-0 -0 -0 -1.25 1.25 0" size="0.025" rgba="0.5 0.5 0.55 1" contype="0" conaffinity="0"/>
      <geom name="q1" type="box" pos="-1.25 -1.25 0" euler="0 0 0" size="0.08 0.08 0.04" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0"/>
      <geom type="capsule" fromto="-1.6699999999999999 -1.25 0 -0.83000000000000007 -1.25 0" size="0.015" rgba=".3 .3 .3 1" contype="0" conaffinity="0"/>
      <geom type="capsule" fromto="-1.25 -1.6699999999999999 0 -1.25 -0.83000000000000007 0" size="0.015" rgba=".3 .3 .3 1" contype="0" conaffinity="0"/>
      <site name="q1_r1" type="cylinder" pos="-1.25 -0.83000000000000007 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.9 0.2 0.2 0.6"/>
      <site name="q1_r2" type="cylinder" pos="-0.83000000000000007 -1.25 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.6 0.6 0.6 0.6"/>
      <site name="q1_r3" type="cylinder" pos="-1.25 -1.6699999999999999 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.6 0.6 0.6 0.6"/>
      <site name="q1_r4" type="cylinder" pos="-1.6699999999999999 -1.25 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.6 0.6 0.6 0.6"/>
      <geom name="q2" type="box" pos="1.25 -1.25 0" euler="0 0 0" size="0.08 0.08 0.04" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0"/>
      <geom type="capsule" fromto="0.83000000000000007 -1.25 0 1.6699999999999999 -1.25 0" size="0.015" rgba=".3 .3 .3 1" contype="0" conaffinity="0"/>
      <geom type="capsule" fromto="1.25 -1.6699999999999999 0 1.25 -0.83000000000000007 0" size="0.015" rgba=".3 .3 .3 1" contype="0" conaffinity="0"/>
      <site name="q2_r1" type="cylinder" pos="1.25 -0.83000000000000007 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.9 0.2 0.2 0.6"/>
      <site name="q2_r2" type="cylinder" pos="1.6699999999999999 -1.25 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.6 0.6 0.6 0.6"/>
      <site name="q2_r3" type="cylinder" pos="1.25 -1.6699999999999999 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.6 0.6 0.6 0.6"/>
      <site name="q2_r4" type="cylinder" pos="0.83000000000000007 -1.25 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.6 0.6 0.6 0.6"/>
      <geom name="q3" type="box" pos="1.25 1.25 0" euler="0 0 0" size="0.08 0.08 0.04" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0"/>
      <geom type="capsule" fromto="0.83000000000000007 1.25 0 1.6699999999999999 1.25 0" size="0.015" rgba=".3 .3 .3 1" contype="0" conaffinity="0"/>
      <geom type="capsule" fromto="1.25 0.83000000000000007 0 1.25 1.6699999999999999 0" size="0.015" rgba=".3 .3 .3 1" contype="0" conaffinity="0"/>
      <site name="q3_r1" type="cylinder" pos="1.25 1.6699999999999999 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.9 0.2 0.2 0.6"/>
      <site name="q3_r2" type="cylinder" pos="1.6699999999999999 1.25 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.6 0.6 0.6 0.6"/>
      <site name="q3_r3" type="cylinder" pos="1.25 0.83000000000000007 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.6 0.6 0.6 0.6"/>
      <site name="q3_r4" type="cylinder" pos="0.83000000000000007 1.25 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.6 0.6 0.6 0.6"/>
      <geom name="q4" type="box" pos="-1.25 1.25 0" euler="0 0 0" size="0.08 0.08 0.04" rgba="0.2 0.2 0.2 1" contype="0" conaffinity="0"/>
      <geom type="capsule" fromto="-1.6699999999999999 1.25 0 -0.83000000000000007 1.25 0" size="0.015" rgba=".3 .3 .3 1" contype="0" conaffinity="0"/>
      <geom type="capsule" fromto="-1.25 0.83000000000000007 0 -1.25 1.6699999999999999 0" size="0.015" rgba=".3 .3 .3 1" contype="0" conaffinity="0"/>
      <site name="q4_r1" type="cylinder" pos="-1.25 1.6699999999999999 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.9 0.2 0.2 0.6"/>
      <site name="q4_r2" type="cylinder" pos="-0.83000000000000007 1.25 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.6 0.6 0.6 0.6"/>
      <site name="q4_r3" type="cylinder" pos="-1.25 0.83000000000000007 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.6 0.6 0.6 0.6"/>
      <site name="q4_r4" type="cylinder" pos="-1.6699999999999999 1.25 0.029999999999999999" euler="0 0 0" size="0.16800000000000001 0.005" rgba="0.6 0.6 0.6 0.6"/>
    </body>
  </worldbody>
  <actuator>
    <general name="q1_r1" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q1_r2" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q1_r3" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q1_r4" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q2_r1" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q2_r2" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q2_r3" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q2_r4" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q3_r1" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q3_r2" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q3_r3" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q3_r4" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q4_r1" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q4_r2" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q4_r3" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
    <general name="q4_r4" joint="frame" gear="0 0 0 0 0 0" dyntype="filter" dynprm="0.02" gainprm="0" ctrllimited="true" ctrlrange="0 2500"/>
  </actuator>
</mujoco>
