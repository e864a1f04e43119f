<!-- The quadrotor of seed 003 (FL-LQR with PSO) as a MuJoCo rigid body.
     The seed's coefficients give m = 1/0.556 = 1.7986 kg, Jx = 1/100 = 0.01,
     Jy = 1/92.59 = 0.0108, Jz = 1/4.629 = 0.216 kg m^2 (and the couplings
     20.52, 19.07, 0.0037 are (Jz - Jy)/Jx, (Jz - Jx)/Jy, (Jy - Jx)/Jz of
     those). Jz > Jx + Jy violates the triangle inequality that every mass
     distribution obeys, so MuJoCo (rightly) refuses it: this body keeps Jx,
     Jy and takes the largest yaw inertia a body with them can have, Jz =
     Jx + Jy = 0.0208 (a flat mass sheet). See docs/FL_LQR_PSO.md.
     The inputs are the seed's: total thrust along body +z (u1, N) and three
     body torques (u2..u4, N m) on the centre site; the arm (0.25 m here) is
     not identifiable from the coefficients and only drawn. World: z up
     (the seed's vehicle frame is z down; controllers/fl_lqr/mujoco_quad.h
     maps between them). No floor to hit: the seed's design does not hold
     altitude, so the vehicle falls; the grid is drawn only. -->
<mujoco model="fl_quad">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="RK4" gravity="0 0 -9.8" density="0" viscosity="0"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="2048" offsamples="0"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.5 0.5 0.5"/>
    <map zfar="100"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.7 0.9" rgb2="0.15 0.2 0.3" width="256" height="256"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.84 0.86" rgb2="0.72 0.74 0.76" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="40 40"/>
    <material name="frame" rgba="0.2 0.2 0.25 1"/>
    <material name="rotor" rgba="0.85 0.3 0.1 0.8"/>
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 50" dir="0 0 -1" directional="true" castshadow="false" diffuse="0.7 0.7 0.7"/>
    <geom name="grid" type="plane" size="200 200 0.1" pos="0 0 -2" material="grid" contype="0" conaffinity="0"/>
    <body name="quad" pos="0 0 0">
      <freejoint name="quad"/>
      <inertial pos="0 0 0" mass="1.798561" diaginertia="0.01 0.0108 0.0208"/>
      <site name="centre" pos="0 0 0" size="0.01"/>
      <geom name="hub" type="box" size="0.06 0.06 0.025" material="frame" contype="0" conaffinity="0" mass="0"/>
      <geom name="arm_x" type="capsule" fromto="-0.25 0 0 0.25 0 0" size="0.012" material="frame" contype="0" conaffinity="0" mass="0"/>
      <geom name="arm_y" type="capsule" fromto="0 -0.25 0 0 0.25 0" size="0.012" material="frame" contype="0" conaffinity="0" mass="0"/>
      <geom name="rotor_f" type="cylinder" pos="0.25 0 0.02" size="0.1 0.004" material="rotor" contype="0" conaffinity="0" mass="0"/>
      <geom name="rotor_b" type="cylinder" pos="-0.25 0 0.02" size="0.1 0.004" material="rotor" contype="0" conaffinity="0" mass="0"/>
      <geom name="rotor_l" type="cylinder" pos="0 0.25 0.02" size="0.1 0.004" material="rotor" contype="0" conaffinity="0" mass="0"/>
      <geom name="rotor_r" type="cylinder" pos="0 -0.25 0.02" size="0.1 0.004" material="rotor" contype="0" conaffinity="0" mass="0"/>
    </body>
  </worldbody>
  <actuator>
    <general name="thrust" site="centre" gear="0 0 1 0 0 0" ctrllimited="false"/>
    <general name="roll_torque" site="centre" gear="0 0 0 1 0 0" ctrllimited="false"/>
    <general name="pitch_torque" site="centre" gear="0 0 0 0 1 0" ctrllimited="false"/>
    <general name="yaw_torque" site="centre" gear="0 0 0 0 0 1" ctrllimited="false"/>
  </actuator>
</mujoco>
