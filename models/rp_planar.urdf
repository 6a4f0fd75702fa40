<?xml version="1.0"?>
<!-- URDF twin of rp_planar.xml: same joints, same inertial data, EE frame "ee" at the
     tip of link 2. Static links are kept as bodies so "ee" exists after import. -->
<robot name="rp_planar">
  <mujoco>
    <compiler fusestatic="false" discardvisual="true"/>
  </mujoco>
  <link name="base_link"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="20" iyy="20" izz="20" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="-2.5 0 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="20" iyy="20" izz="20" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="ee"/>
  <joint name="q1" type="continuous">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="q2" type="prismatic">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.1" upper="8" effort="10000" velocity="100"/>
  </joint>
  <joint name="ee_fixed" type="fixed">
    <parent link="link2"/>
    <child link="ee"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
