<!-- 2R robot with elastic joints of seed 003 ex. 2c, in a vertical plane with gravity:
     exactly the reduced model (3)-(4)
       link side   M(q) q'' + c(q, q') + g(q) + K (q - theta) = 0
       motor side  M_m theta'' + K (theta - q) = tau
     with diagonal M_m and K. Links: 1 m, 1 kg uniform rods (as planar2r_vertical.xml), joints
     q1, q2. Motors: rotors "rotor1", "rotor2" with joints theta1, theta2 and inertia 0.05 kg m^2
     about their axes, mounted on the base frame (not on the links), so the rotors' kinetic
     energy is 1/2 theta'^T M_m theta' with no coupling to the links, as the reduced model
     assumes. Springs: fixed tendons "spring1", "spring2" of length q_i - theta_i with stiffness
     K = 100 N m/rad. The motor torque tau acts on theta (qfrc_applied of theta1, theta2). -->
<mujoco model="elastic_joint_2r">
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
    <geom name="floor" type="plane" pos="0 0 -2.2" size="3 3 0.1" material="grid"/>
    <body name="base" quat="0.7071067811865476 0.7071067811865476 0 0">
      <geom name="base" type="cylinder" size="0.08 0.04" rgba="0.3 0.3 0.3 1"/>
      <body name="link1">
        <joint name="q1" type="hinge" axis="0 0 1"/>
        <inertial pos="0.5 0 0" mass="1" diaginertia="8.333333333333333e-11 0.08333333333333333 0.08333333333333333"/>
        <geom name="link1" type="capsule" fromto="0 0 0 1 0 0" size="0.04" rgba="0.25 0.45 0.75 1"/>
        <body name="link2" pos="1 0 0">
          <joint name="q2" type="hinge" axis="0 0 1"/>
          <inertial pos="0.5 0 0" mass="1" diaginertia="8.333333333333333e-11 0.08333333333333333 0.08333333333333333"/>
          <geom name="link2" type="capsule" fromto="0 0 0 1 0 0" size="0.04" rgba="0.85 0.55 0.2 1"/>
          <site name="ee" pos="1 0 0" size="0.03" rgba="0.8 0.1 0.1 1"/>
        </body>
      </body>
      <body name="rotor1" pos="0 0 -0.15">
        <joint name="theta1" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="0.5" diaginertia="0.03 0.03 0.05"/>
        <geom name="rotor1" type="cylinder" size="0.12 0.03" rgba="0.5 0.5 0.55 1"/>
        <geom name="rotor1_mark" type="box" pos="0.09 0 0.035" size="0.03 0.01 0.005" rgba="0.9 0.9 0.2 1"/>
      </body>
      <body name="rotor2" pos="0 0 -0.3">
        <joint name="theta2" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="0.5" diaginertia="0.03 0.03 0.05"/>
        <geom name="rotor2" type="cylinder" size="0.12 0.03" rgba="0.45 0.45 0.5 1"/>
        <geom name="rotor2_mark" type="box" pos="0.09 0 -0.035" size="0.03 0.01 0.005" rgba="0.9 0.9 0.2 1"/>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="spring1" stiffness="100">
      <joint joint="q1" coef="1"/>
      <joint joint="theta1" coef="-1"/>
    </fixed>
    <fixed name="spring2" stiffness="100">
      <joint joint="q2" coef="1"/>
      <joint joint="theta2" coef="-1"/>
    </fixed>
  </tendon>
</mujoco>
