<!-- Spatial 4R robot (a 4-dof Franka-like arm) of seed 004 ex. 1-2. DH (Tab. 1):
     alpha = (-pi/2, 0, -pi/2, 0), a = (0, a2, a3, 0), d = (d1, 0, 0, d4), theta_i = q_i, with
     d1 = 0.333, a2 = 0.45, a3 = 0.1, d4 = 0.5 m. Frame 0 = world (z0 up, gravity -z0). Body
     "link<i>" is DH frame i-1 rotated by q_i about z_{i-1}; the constant part of row i
     (Trans_z(d_i) Trans_x(a_i) Rot_x(alpha_i)) places the next body. Site "frame4" is DH
     frame 4 (in body "frame4", fixed to link4), site "tcp" the TCP (0, 0.1, 0.2) m in frame 4. Link masses 4, 3, 2, 1.5 kg
     (inertial data in the body frames, as below). -->
<mujoco model="spatial4r">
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
    <!-- The floor below the reach at q = 0 (O4 at z = d1 - d4 < 0): the arm hangs over a pedestal. -->
    <geom name="floor" type="plane" pos="0 0 -0.45" size="2 2 0.1" material="grid"/>
    <geom name="pedestal" type="cylinder" fromto="0 0 -0.45 0 0 0" size="0.08" rgba="0.45 0.45 0.48 1"/>
    <body name="link1" pos="0 0 0" quat="1 0 0 0">
      <joint name="q1" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0.1665" mass="4.0" diaginertia="0.04 0.04 0.01"/>
      <geom name="link1" type="cylinder" fromto="0 0 0 0 0 0.333" size="0.06" rgba="0.9 0.9 0.9 1"/>
      <body name="link2" pos="0 0 0.333" quat="0.7071067811865476 -0.7071067811865475 0 0">
        <joint name="q2" type="hinge" axis="0 0 1"/>
        <inertial pos="0.225 0 0" mass="3.0" diaginertia="0.005 0.06 0.06"/>
        <geom name="link2" type="capsule" fromto="0 0 0 0.45 0 0" size="0.05" rgba="0.25 0.45 0.75 1"/>
        <body name="link3" pos="0.45 0 0" quat="1.0 0.0 0 0">
          <joint name="q3" type="hinge" axis="0 0 1"/>
          <inertial pos="0.05 0 0" mass="2.0" diaginertia="0.004 0.004 0.004"/>
          <geom name="link3" type="capsule" fromto="0 0 0 0.1 0 0" size="0.045" rgba="0.9 0.9 0.9 1"/>
          <body name="link4" pos="0.1 0 0" quat="0.7071067811865476 -0.7071067811865475 0 0">
            <joint name="q4" type="hinge" axis="0 0 1"/>
            <inertial pos="0 0 0.25" mass="1.5" diaginertia="0.03 0.03 0.003"/>
            <geom name="link4" type="capsule" fromto="0 0 0 0 0 0.5" size="0.04" rgba="0.85 0.55 0.2 1"/>
            <!-- DH frame 4 as a massless child body (as in the URDF twin), so that moving it (d4)
                 carries the TCP along. -->
            <body name="frame4" pos="0 0 0.5">
              <site name="frame4" size="0.02"/>
              <site name="tcp" pos="0 0.1 0.2" size="0.02" rgba="0.8 0.1 0.1 1"/>
              <geom name="tool" type="capsule" fromto="0 0 0 0 0.1 0.2" size="0.015" mass="0" rgba="0.3 0.3 0.3 1"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
