<?xml version="1.0"?>
<!-- URDF twin of nao_left_arm.xml: same joints (names, axes, limits) and inertial data;
     link "hand_base" is DH frame 4. Static links are kept as bodies. -->
<robot name="nao_left_arm">
  <mujoco>
    <compiler fusestatic="false" discardvisual="true"/>
  </mujoco>
  <link name="torso"/>
  <link name="LShoulder">
    <inertial>
      <origin xyz="-0.00165 -0.02663 0.00014" rpy="0 0 0"/>
      <mass value="0.09304"/>
      <inertia ixx="3.1e-05" iyy="1.4e-05" izz="3.1e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="LShoulderPitch" type="revolute">
    <parent link="torso"/>
    <child link="LShoulder"/>
    <origin xyz="0 0.098 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0857" upper="2.0857" effort="10" velocity="8"/>
  </joint>
  <link name="LBicep">
    <inertial>
      <origin xyz="0.02455 0.00563 0.0033" rpy="0 0 0"/>
      <mass value="0.15777"/>
      <inertia ixx="8.7e-05" iyy="0.00026" izz="0.00025" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="LShoulderRoll" type="revolute">
    <parent link="LShoulder"/>
    <child link="LBicep"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.3142" upper="1.3265" effort="10" velocity="8"/>
  </joint>
  <link name="LElbow">
    <inertial>
      <origin xyz="-0.02744 0.0 -0.00014" rpy="0 0 0"/>
      <mass value="0.06483"/>
      <inertia ixx="5.6e-06" iyy="7.7e-05" izz="7.8e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="LElbowYaw" type="revolute">
    <parent link="LBicep"/>
    <child link="LElbow"/>
    <origin xyz="0.105 0.015 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0857" upper="2.0857" effort="10" velocity="8"/>
  </joint>
  <link name="LForeArm">
    <inertial>
      <origin xyz="0.02556 0.00281 0.00076" rpy="0 0 0"/>
      <mass value="0.07761"/>
      <inertia ixx="2.6e-05" iyy="2.8e-05" izz="3.9e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="LElbowRoll" type="revolute">
    <parent link="LElbow"/>
    <child link="LForeArm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5446" upper="-0.0349" effort="10" velocity="8"/>
  </joint>
  <link name="hand_base"/>
  <joint name="hand_base_fixed" type="fixed">
    <parent link="LForeArm"/>
    <child link="hand_base"/>
    <origin xyz="0.05595 0 0" rpy="0 0 0"/>
  </joint>
</robot>
