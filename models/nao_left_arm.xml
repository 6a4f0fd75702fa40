<!-- Left arm of the NAO humanoid (H25), 4 dof, of seed 002 ex. 1, in the torso frame
     (x forward, y to the robot's left, z up; gravity -z). Joints with NAO's own axes and
     positive senses, zero = arm stretched forward (q_NAO):
       LShoulderPitch about +y at the shoulder (0, ShoulderOffsetY, ShoulderOffsetZ)
       LShoulderRoll  about +z at the shoulder
       LElbowYaw      about +x at the elbow, (UpperArmLength, ElbowOffsetY, 0) from the shoulder
       LElbowRoll     about +z at the elbow
     Site "hand_base" is the end of the lower arm, LowerArmLength from the elbow (the hand
     base, origin of DH frame 4, with its axes). Lengths of the technical sheet, in metres:
     ShoulderOffsetY = 0.098, ShoulderOffsetZ = 0.100, UpperArmLength = 0.105,
     ElbowOffsetY = 0.015, LowerArmLength = 0.05595. Joint ranges of the NAO H25 datasheet [rad].
     Masses and centres of mass approximate the NAO H25 mass sheet; inertias are small
     estimates. The DH table derived for this arm is in models/README.md:
       q_DH = q_NAO + (0, pi/2, 0, -pi/2). -->
<mujoco model="nao_left_arm">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="RK4" gravity="0 0 -9.81"/>
  <visual>
    <global offwidth="1280" offheight="720" fovy="45"/>
    <quality shadowsize="0" offsamples="2"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/>
    <scale framelength="0.05" framewidth="0.004"/>
  </visual>
  <default>
    <geom contype="0" conaffinity="0"/>
  </default>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.93 0.95 0.98" rgb2="0.62 0.72 0.84" width="128" height="128"/>
  </asset>
  <worldbody>
    <light pos="0.5 0.5 1" dir="-0.4 -0.4 -1" directional="true" diffuse="0.4 0.4 0.4" castshadow="false"/>
    <body name="torso">
      <geom name="torso" type="box" pos="0 0 0.02" size="0.04 0.07 0.09" rgba="0.9 0.9 0.9 1"/>
      <site name="torso" size="0.01"/>
      <body name="LShoulder" pos="0 0.098 0.1">
        <joint name="LShoulderPitch" type="hinge" axis="0 1 0" range="-2.0857 2.0857"/>
        <inertial pos="-0.00165 -0.02663 0.00014" mass="0.09304" diaginertia="3.1e-05 1.4e-05 3.1e-05"/>
        <geom name="LShoulder" type="sphere" size="0.025" rgba="0.9 0.9 0.9 1"/>
        <body name="LBicep" pos="0 0 0">
          <joint name="LShoulderRoll" type="hinge" axis="0 0 1" range="-0.3142 1.3265"/>
          <inertial pos="0.02455 0.00563 0.0033" mass="0.15777" diaginertia="8.7e-05 0.00026 0.00025"/>
          <geom name="LBicep" type="capsule" fromto="0 0 0 0.105 0.015 0" size="0.022" rgba="0.95 0.6 0.2 1"/>
          <body name="LElbow" pos="0.105 0.015 0">
            <joint name="LElbowYaw" type="hinge" axis="1 0 0" range="-2.0857 2.0857"/>
            <inertial pos="-0.02744 0.0 -0.00014" mass="0.06483" diaginertia="5.6e-06 7.7e-05 7.8e-05"/>
            <geom name="LElbow" type="sphere" size="0.02" rgba="0.9 0.9 0.9 1"/>
            <body name="LForeArm" pos="0 0 0">
              <joint name="LElbowRoll" type="hinge" axis="0 0 1" range="-1.5446 -0.0349"/>
              <inertial pos="0.02556 0.00281 0.00076" mass="0.07761" diaginertia="2.6e-05 2.8e-05 3.9e-05"/>
              <geom name="LForeArm" type="capsule" fromto="0 0 0 0.05595 0 0" size="0.02" rgba="0.95 0.6 0.2 1"/>
              <site name="hand_base" pos="0.05595 0 0" size="0.012" rgba="0.8 0.1 0.1 1"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
