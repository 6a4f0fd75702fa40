<!-- Mass-pulley system of seed 000 ex. 3, Fig. 2(b): mass B [kg] on a frictionless
     horizontal table, position theta [m] (joint "theta", +x towards the pulley), driven by
     the force F; an elastic cable of stiffness K [N/m] over a massless pulley holds mass
     M [kg] at position q [m] (joint "q", +down). The fixed tendon "stretch" = theta - q
     carries the spring:  B theta'' + K (theta - q) = F,  M q'' + K (q - theta) - M g0 = 0.
     The spatial tendon "cable" only draws the cable over the pulley. -->
<mujoco model="mass_pulley_elastic">
  <compiler angle="radian"/>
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
    <geom name="floor" type="plane" pos="0 0 -1.9" size="3 3 0.1" material="grid"/>
    <light pos="0 -2 3" dir="0 0.5 -1" directional="true" diffuse="0.4 0.4 0.4" castshadow="false"/>
    <geom name="table" type="box" pos="0 0 -0.05" size="1.2 0.3 0.05" rgba="0.55 0.42 0.3 1"/>
    <geom name="leg" type="box" pos="1.15 0 -1.0" size="0.05 0.3 0.9" rgba="0.45 0.35 0.25 1"/>
    <geom name="pulley" type="cylinder" pos="1.25 0 0.1" zaxis="0 1 0" size="0.1 0.03" rgba="0.3 0.3 0.3 1"/>
    <site name="pulley_top" pos="1.25 0 0.2" size="0.005"/>
    <site name="pulley_side" pos="1.35 0 0.1" size="0.005"/>
    <body name="B" pos="0 0 0.1">
      <joint name="theta" type="slide" axis="1 0 0"/>
      <inertial pos="0 0 0" mass="2" diaginertia="0.01 0.01 0.01"/>
      <geom name="B" type="box" size="0.15 0.12 0.1" rgba="0.25 0.45 0.75 1"/>
      <site name="B_hook" pos="0.15 0 0.1" size="0.01"/>
    </body>
    <body name="M" pos="1.35 0 -0.6">
      <joint name="q" type="slide" axis="0 0 -1"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <geom name="M" type="box" size="0.08 0.08 0.08" rgba="0.8 0.3 0.2 1"/>
      <site name="M_hook" pos="0 0 0.08" size="0.01"/>
    </body>
  </worldbody>
  <tendon>
    <fixed name="stretch" stiffness="200">
      <joint joint="theta" coef="1"/>
      <joint joint="q" coef="-1"/>
    </fixed>
  </tendon>
  <tendon>
    <spatial name="cable" width="0.008" rgba="0.1 0.1 0.1 1">
      <site site="B_hook"/>
      <site site="pulley_top"/>
      <site site="pulley_side"/>
      <site site="M_hook"/>
    </spatial>
  </tendon>
</mujoco>
