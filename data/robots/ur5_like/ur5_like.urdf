<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!--
  ur5_like: a 6-DOF industrial arm with the kinematics of a UR5 (standard UR DH parameters
  d1=0.089159, a2=-0.425, a3=-0.39225, d4=0.10915, d5=0.09465, d6=0.0823), laid out in the
  classic ROS ur_description frame convention.

  Chain: base_link -> tool0 (6 revolute joints). Axes: shoulder_pan z; shoulder_lift, elbow and
  wrist_1 parallel (y); wrist_2 z; wrist_3 y.
  At q = 0 the arm is stretched out horizontally along +x of base_link;
  q = (0, -pi/2, 0, 0, 0, 0) is the upright pose.
  tool0 at q = 0: (0.81725, 0.19145, -0.005491) in base_link, and
  (-0.81725, -0.19145, -0.005491) in the DH-oriented "base" frame.

  Geometry is made of primitives only (cylinders), sized roughly like the real arm; each
  <visual> equals its <collision>.
-->
<robot name="ur5_like">

  <!-- ============================== links ============================== -->

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.007758" ixy="0" ixz="0" iyy="0.007758" iyz="0" izz="0.01125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.075" length="0.08"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.075" length="0.08"/>
      </geometry>
    </collision>
  </link>

  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.01027" ixy="0" ixz="0" iyy="0.01027" iyz="0" izz="0.00666"/>
    </inertial>
    <!-- shoulder pan housing, about z -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.15"/>
      </geometry>
    </visual>
    <!-- side boss towards the shoulder lift joint, about y -->
    <visual>
      <origin xyz="0 0.06 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.12"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.15"/>
      </geometry>
    </collision>
    <collision>
      <origin xyz="0 0.06 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.12"/>
      </geometry>
    </collision>
  </link>

  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0 0 0.2125" rpy="0 0 0"/>
      <mass value="8.4"/>
      <inertia ixx="0.1317" ixy="0" ixz="0" iyy="0.1317" iyz="0" izz="0.0105"/>
    </inertial>
    <!-- shoulder lift housing, about y -->
    <visual>
      <origin xyz="0 0.005 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.11"/>
      </geometry>
    </visual>
    <!-- upper arm tube, along z -->
    <visual>
      <origin xyz="0 0 0.2125" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.425"/>
      </geometry>
    </visual>
    <!-- elbow housing, about y -->
    <visual>
      <origin xyz="0 0 0.425" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.055" length="0.15"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0.005 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.11"/>
      </geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.2125" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.425"/>
      </geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.425" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.055" length="0.15"/>
      </geometry>
    </collision>
  </link>

  <link name="forearm_link">
    <inertial>
      <origin xyz="0 0 0.196" rpy="0 0 0"/>
      <mass value="2.3"/>
      <inertia ixx="0.03041" ixy="0" ixz="0" iyy="0.03041" iyz="0" izz="0.00184"/>
    </inertial>
    <!-- elbow side housing, about y -->
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.1"/>
      </geometry>
    </visual>
    <!-- forearm tube, along z -->
    <visual>
      <origin xyz="0 0 0.196125" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.39225"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.1"/>
      </geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.196125" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.39225"/>
      </geometry>
    </collision>
  </link>

  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.002047" ixy="0" ixz="0" iyy="0.001215" iyz="0" izz="0.002047"/>
    </inertial>
    <!-- wrist 1 housing, about y -->
    <visual>
      <origin xyz="0 0.02 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.12"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0.02 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.12"/>
      </geometry>
    </collision>
  </link>

  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.002047" ixy="0" ixz="0" iyy="0.002047" iyz="0" izz="0.001215"/>
    </inertial>
    <!-- wrist 2 housing, about z -->
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.12"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.12"/>
      </geometry>
    </collision>
  </link>

  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0.04115 0" rpy="0 0 0"/>
      <mass value="0.19"/>
      <inertia ixx="0.0001832" ixy="0" ixz="0" iyy="0.000152" iyz="0" izz="0.0001832"/>
    </inertial>
    <!-- wrist 3 housing and tool flange, about y -->
    <visual>
      <origin xyz="0 0.04115 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.0823"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0.04115 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.0823"/>
      </geometry>
    </collision>
  </link>

  <!-- end-effector frame (x along the flange normal) -->
  <link name="ee_link"/>

  <!-- tool flange frame (z along the flange normal, ROS-Industrial convention) -->
  <link name="tool0"/>

  <!-- base frame with the orientation of the DH base frame (ROS-Industrial convention) -->
  <link name="base"/>

  <!-- ============================== joints ============================= -->

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.15"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.15"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 -0.1197 0.425" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.15"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.2"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0.093 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.2"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.2"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>

  <joint name="ee_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="ee_link"/>
    <origin xyz="0 0.0823 0" rpy="0 0 1.5707963267948966"/>
  </joint>

  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/>
  </joint>

  <joint name="base_link-base_fixed_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 -3.141592653589793"/>
  </joint>

</robot>
