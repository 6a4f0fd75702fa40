<!-- Planar 3R robot of seed 000 ex. 1 (L = 1) and 002 ex. 3 (l = 2, set by the scenario), horizontal plane.
     3 revolute joints about the base z axis, links of length L = 1.0 m, each a uniform rod of
     1.0 kg: a thin rod, inertia mL^2/12 = 0.0833333 kg m^2 about its centre, normal to the rod, as the
     exercises state (the drawn capsule's radius adds none; the axial inertia, which planar motion never
     excites, is 1e-9 of it because MuJoCo needs it positive).
     Body "link<i>" is frame i-1 rotated by q_i; site "ee" is the tip. The plane of motion is horizontal (gravity normal to it, g(q) = 0).
     Scenario parameters (link length, masses) rewrite these values. -->
<mujoco model="planar3r">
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
    <material name="grid" texture="grid" texrepeat="2 2" texuniform="true" reflectance="0"/>
  </asset>
  <worldbody>
    <light pos="0 -2 4" dir="0 0.4 -1" directional="true" diffuse="0.4 0.4 0.4" castshadow="false"/>
    <geom name="floor" type="plane" pos="0 0 -0.1" size="4.0 4.0 0.1" material="grid"/>
    <body name="base" quat="1 0 0 0">
      <geom name="base" type="cylinder" size="0.08 0.04" rgba="0.3 0.3 0.3 1"/>
      <body name="link1" pos="0 0 0">
        <joint name="q1" type="hinge" axis="0 0 1"/>
        <inertial pos="0.5 0 0" mass="1.0" diaginertia="8.333333333333333e-11 0.08333333333333333 0.08333333333333333"/>
        <geom name="link1" type="capsule" fromto="0 0 0 1.0 0 0" size="0.04" rgba="0.25 0.45 0.75 1"/>
        <body name="link2" pos="1.0 0 0">
          <joint name="q2" type="hinge" axis="0 0 1"/>
          <inertial pos="0.5 0 0" mass="1.0" diaginertia="8.333333333333333e-11 0.08333333333333333 0.08333333333333333"/>
          <geom name="link2" type="capsule" fromto="0 0 0 1.0 0 0" size="0.04" rgba="0.85 0.55 0.2 1"/>
          <body name="link3" pos="1.0 0 0">
            <joint name="q3" type="hinge" axis="0 0 1"/>
            <inertial pos="0.5 0 0" mass="1.0" diaginertia="8.333333333333333e-11 0.08333333333333333 0.08333333333333333"/>
            <geom name="link3" type="capsule" fromto="0 0 0 1.0 0 0" size="0.04" rgba="0.3 0.65 0.35 1"/>
            <site name="ee" pos="1.0 0 0" size="0.03" rgba="0.8 0.1 0.1 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
