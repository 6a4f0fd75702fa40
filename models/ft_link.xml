<!-- Link with a force/torque sensor of seed 003 ex. 1: a rigid link of length L = 1 m and
     square cross-section of side D = 0.2 m, fixed to the world at its proximal end where the
     F/T sensor sits. Sensor frame (site "ft"): origin at the proximal end's centre, z along
     the link's axis, x and y along the sides of the section; the link occupies
     [-D/2, D/2] x [-D/2, D/2] x [0, L] in it. The upper face is y = +D/2.
     Sensors "ft_force" and "ft_torque" report, in the sensor frame, what MuJoCo defines: the
     force and moment the mount exerts on the link (about the site). With gravity off (the
     exercise's sensor reads the contact alone) and a contact force f_c at p_c they read
     -f_c and -(p_c x f_c); the exercise's sensor reads the wrench the link transmits,
     f_s = f_c and mu_s = p_c x f_c, i.e. their negatives. -->
<mujoco model="ft_link">
  <compiler angle="radian"/>
  <option timestep="0.001" gravity="0 0 0"/>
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
  </asset>
  <worldbody>
    <light pos="1 -1 3" dir="-0.3 0.3 -1" directional="true" diffuse="0.4 0.4 0.4" castshadow="false"/>
    <geom name="mount" type="box" pos="0 0 -0.05" size="0.2 0.2 0.05" rgba="0.3 0.3 0.3 1"/>
    <body name="link" pos="0 0 0">
      <inertial pos="0 0 0.5" mass="2" diaginertia="0.1733 0.1733 0.0133"/>
      <geom name="link" type="box" pos="0 0 0.5" size="0.1 0.1 0.5" rgba="0.6 0.65 0.7 0.8"/>
      <geom name="upper_face" type="box" pos="0 0.1 0.5" size="0.1 0.002 0.5" rgba="0.85 0.55 0.2 1"/>
      <site name="ft" pos="0 0 0" size="0.03" rgba="0.8 0.1 0.1 1"/>
    </body>
  </worldbody>
  <sensor>
    <force name="ft_force" site="ft"/>
    <torque name="ft_torque" site="ft"/>
  </sensor>
</mujoco>
