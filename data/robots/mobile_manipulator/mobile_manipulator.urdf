<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!--
  mobile_manipulator: a differential-drive mobile base with a prismatic torso lift and a 6-DOF arm.

  Tree: base_footprint (root, on the floor) -> base_link (chassis centre, 0.175 m above the floor)
        -> left/right drive wheels (continuous), caster (fixed ball caster)
        -> torso_lift_joint (prismatic along z, 0 .. 0.35 m) -> torso_link
        -> arm_mount_joint (fixed) -> arm_base_link -> ... -> arm_tool0.
  Chassis: box 0.6 x 0.5 x 0.25 m, bottom 0.05 m above the floor; a fixed outer lift column
  (0.24 x 0.24 x 0.3 m) sits on the chassis, the moving inner column (torso_link) slides in it.
  The arm has the same kinematics as ur5_like (UR5 DH parameters), every name prefixed "arm_".
  arm_base_link is at (-0.1, 0, 0.9) in base_footprint at torso_lift_joint = 0, and 0.35 m
  higher at the upper limit. At q = 0 the arm points forward (+x).
  arm_tool0 at q = 0: (0.71725, 0.19145, 0.894509) in base_footprint.

  Geometry is made of primitives only (boxes, cylinders, spheres); each <visual> equals its <collision>.
-->
<robot name="mobile_manipulator">

  <!-- ============================ mobile base ============================ -->

  <!-- floor frame, root of the tree -->
  <link name="base_footprint"/>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="40.0"/>
      <inertia ixx="1.042" ixy="0" ixz="0" iyy="1.408" iyz="0" izz="2.033"/>
    </inertial>
    <!-- chassis -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.6 0.5 0.25"/>
      </geometry>
    </visual>
    <!-- fixed outer column of the torso lift -->
    <visual>
      <origin xyz="-0.1 0 0.275" rpy="0 0 0"/>
      <geometry>
        <box size="0.24 0.24 0.3"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.6 0.5 0.25"/>
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.1 0 0.275" rpy="0 0 0"/>
      <geometry>
        <box size="0.24 0.24 0.3"/>
      </geometry>
    </collision>
  </link>

  <link name="left_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.005417" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005417"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.05"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.05"/>
      </geometry>
    </collision>
  </link>

  <link name="right_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.005417" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005417"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.05"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.05"/>
      </geometry>
    </collision>
  </link>

  <link name="caster_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>

  <!-- moving inner column of the torso lift; its top face carries the arm -->
  <link name="torso_link">
    <inertial>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <mass value="10.0"/>
      <inertia ixx="0.5021" ixy="0" ixz="0" iyy="0.5021" iyz="0" izz="0.06667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.2 0.75"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.2 0.75"/>
      </geometry>
    </collision>
  </link>

  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.175" rpy="0 0 0"/>
  </joint>

  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel_link"/>
    <origin xyz="0 0.29 -0.075" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="50.0" velocity="15.0"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>

  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel_link"/>
    <origin xyz="0 -0.29 -0.075" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="50.0" velocity="15.0"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>

  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_link"/>
    <origin xyz="-0.22 0 -0.125" rpy="0 0 0"/>
  </joint>

  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_link"/>
    <origin xyz="-0.1 0 0.125" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.35" effort="500.0" velocity="0.1"/>
    <dynamics damping="10.0" friction="0.0"/>
  </joint>

  <joint name="arm_mount_joint" type="fixed">
    <parent link="torso_link"/>
    <child link="arm_base_link"/>
    <origin xyz="0 0 0.6" rpy="0 0 0"/>
  </joint>

  <!-- ================================ arm ================================ -->

  <link name="arm_base_link">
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

  <link name="arm_shoulder_link">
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

  <link name="arm_upper_arm_link">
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

  <link name="arm_forearm_link">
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

  <link name="arm_wrist_1_link">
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

  <link name="arm_wrist_2_link">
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

  <link name="arm_wrist_3_link">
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
  <link name="arm_ee_link"/>

  <!-- tool flange frame (z along the flange normal) -->
  <link name="arm_tool0"/>

  <joint name="arm_shoulder_pan_joint" type="revolute">
    <parent link="arm_base_link"/>
    <child link="arm_shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.15"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>

  <joint name="arm_shoulder_lift_joint" type="revolute">
    <parent link="arm_shoulder_link"/>
    <child link="arm_upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.15"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>

  <joint name="arm_elbow_joint" type="revolute">
    <parent link="arm_upper_arm_link"/>
    <child link="arm_forearm_link"/>
    <origin xyz="0 -0.1197 0.425" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.15"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>

  <joint name="arm_wrist_1_joint" type="revolute">
    <parent link="arm_forearm_link"/>
    <child link="arm_wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.2"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>

  <joint name="arm_wrist_2_joint" type="revolute">
    <parent link="arm_wrist_1_link"/>
    <child link="arm_wrist_2_link"/>
    <origin xyz="0 0.093 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.2"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>

  <joint name="arm_wrist_3_joint" type="revolute">
    <parent link="arm_wrist_2_link"/>
    <child link="arm_wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.2"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>

  <joint name="arm_ee_fixed_joint" type="fixed">
    <parent link="arm_wrist_3_link"/>
    <child link="arm_ee_link"/>
    <origin xyz="0 0.0823 0" rpy="0 0 1.5707963267948966"/>
  </joint>

  <joint name="arm_tool0_fixed_joint" type="fixed">
    <parent link="arm_wrist_3_link"/>
    <child link="arm_tool0"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/>
  </joint>

</robot>
