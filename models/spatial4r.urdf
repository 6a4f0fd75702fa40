<?xml version="1.0"?>
<!-- URDF twin of spatial4r.xml: same joints and inertial data; link "frame4" is DH frame 4,
     link "tcp" the TCP. Static links are kept as bodies. -->
<robot name="spatial4r">
  <mujoco>
    <compiler fusestatic="false" discardvisual="true"/>
  </mujoco>
  <link name="base_link"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.1665" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.04" iyy="0.04" izz="0.01" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="q1" type="continuous">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.225 0 0" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.005" iyy="0.06" izz="0.06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="q2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.333" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.004" iyy="0.004" izz="0.004" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="q3" type="continuous">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.45 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.03" iyy="0.03" izz="0.003" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="q4" type="continuous">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.1 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="frame4"/>
  <joint name="frame4_fixed" type="fixed">
    <parent link="link4"/>
    <child link="frame4"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
  <link name="tcp"/>
  <joint name="tcp_fixed" type="fixed">
    <parent link="frame4"/>
    <child link="tcp"/>
    <origin xyz="0 0.1 0.2" rpy="0 0 0"/>
  </joint>
</robot>
