<!-- RP planar robot of seed 000 ex. 2 on a horizontal plane.
     q1: revolute about the vertical z axis through the origin [rad].
     q2: prismatic, distance [m] from axis 1 to the end-effector P along link 2.
     Link 2: mass m2, centre of mass d_c2 behind P, barycentric inertia I2 about z.
     Link 1: inertia I1 about axis 1, centre of mass on the axis (its mass does not enter
     the planar dynamics). Gravity is normal to the plane, so g(q) = 0.
     Scenario parameters m2, dc2, I1, I2 rewrite the inertial values below. -->
<mujoco model="rp_planar">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="RK4" gravity="0 0 -9.81"/>
  <visual>
    <global offwidth="1280" offheight="720" fovy="45"/>
    <quality shadowsize="0" offsamples="2"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/>
  </visual>
  <default>
    <geom contype="0" conaffinity="0"/>
  </default>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.93 0.95 0.98" rgb2="0.62 0.72 0.84" width="128" height="128"/>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.82 0.84 0.86" rgb2="0.70 0.72 0.75"/>
    <material name="grid" texture="grid" texrepeat="1 1" texuniform="true" reflectance="0"/>
    <material name="link1" rgba="0.25 0.45 0.75 1"/>
    <material name="link2" rgba="0.85 0.55 0.2 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 8" dir="0 0 -1" directional="true" diffuse="0.4 0.4 0.4" castshadow="false"/>
    <geom name="floor" type="plane" size="8 8 0.1" pos="0 0 -0.35" material="grid"/>
    <geom name="base" type="cylinder" size="0.3 0.15" pos="0 0 -0.2" rgba="0.3 0.3 0.3 1"/>
    <body name="link1">
      <joint name="q1" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="5" diaginertia="20 20 20"/>
      <geom name="hub" type="cylinder" size="0.22 0.12" material="link1"/>
      <geom name="guide" type="box" pos="0.6 0 0" size="0.6 0.12 0.1" material="link1"/>
      <body name="link2">
        <joint name="q2" type="slide" axis="1 0 0" range="0.1 8"/>
        <inertial pos="-2.5 0 0" mass="10" diaginertia="20 20 20"/>
        <geom name="beam" type="capsule" fromto="-4 0 0 0 0 0" size="0.07" material="link2"/>
        <site name="ee" pos="0 0 0" size="0.11" rgba="0.8 0.1 0.1 1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
