<?xml version="1.0"?>
<!-- URDF twin of polar2r_payload.xml: same joints (q1 about z0, q2 about the DH z1 axis), same
     inertial data; link "tip" is DH frame 2. Static links are kept as bodies. -->
<robot name="polar2r_payload">
  <mujoco>
    <compiler fusestatic="false" discardvisual="true"/>
  </mujoco>
  <link name="base_link"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.042916666666666665" iyy="0.042916666666666665" izz="0.0025" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.3 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.000675" iyy="0.0453375" izz="0.0453375" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="tip"/>
  <joint name="q1" type="continuous">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="q2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.5" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="tip_fixed" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0.6 0 0" rpy="0 0 0"/>
  </joint>
  <link name="payload">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01" iyy="0.02" izz="0.03" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="payload_fixed" type="fixed">
    <parent link="link2"/>
    <child link="payload"/>
    <origin xyz="0.6 0 0" rpy="0 0 0"/>
  </joint>
</robot>
