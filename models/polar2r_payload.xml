<!-- Polar 2R robot of seed 003 ex. 3 with its payload. DH (Tab. 1): alpha1 = pi/2, a1 = 0,
     d1 = 0.5 m, theta1 = q1; alpha2 = 0, a2 = 0.6 m, d2 = 0, theta2 = q2. First axis vertical,
     gravity along -z0. Body "link2" is DH frame 1 rotated by q2; site "tip" is DH frame 2.
     Link 1: 2 kg cylinder on axis 1 (r = 0.05 m, h = d1), only its inertia about z0 acts.
     Link 2: 1.5 kg uniform cylinder r = 0.03 m from O1 to O2 (com at a2/2).
     Payload: m_p = 2 kg, barycentric inertia diag(0.01, 0.02, 0.03) kg m^2 in frame-2 axes,
     com at O2. The payload-free twin is polar2r.xml (identical but for the payload body). -->
<mujoco model="polar2r_payload">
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
    <material name="grid" texture="grid" texrepeat="4 4" texuniform="true" reflectance="0"/>
  </asset>
  <worldbody>
    <light pos="1 1 3" dir="-0.3 -0.3 -1" directional="true" diffuse="0.4 0.4 0.4" castshadow="false"/>
    <geom name="floor" type="plane" size="2 2 0.1" material="grid"/>
    <body name="link1">
      <joint name="q1" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0.25" mass="2" diaginertia="0.042916666666666665 0.042916666666666665 0.0025"/>
      <geom name="column" type="cylinder" fromto="0 0 0 0 0 0.5" size="0.05" rgba="0.25 0.45 0.75 1"/>
      <body name="link2" pos="0 0 0.5" quat="0.7071067811865476 0.7071067811865476 0 0">
        <joint name="q2" type="hinge" axis="0 0 1"/>
        <inertial pos="0.3 0 0" mass="1.5" diaginertia="0.000675 0.0453375 0.0453375"/>
        <geom name="arm" type="capsule" fromto="0 0 0 0.6 0 0" size="0.03" rgba="0.85 0.55 0.2 1"/>
        <site name="tip" pos="0.6 0 0" size="0.02"/>
        <body name="payload" pos="0.6 0 0">
          <inertial pos="0 0 0" mass="2" diaginertia="0.01 0.02 0.03"/>
          <geom name="payload" type="box" size="0.06 0.05 0.04" rgba="0.5 0.3 0.75 1"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
