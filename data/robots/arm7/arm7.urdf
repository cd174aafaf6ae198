<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!--
  arm7: a 7-DOF anthropomorphic (spherical shoulder - revolute elbow - spherical wrist) arm.

  Chain: arm7_link_0 -> arm7_link_ee (7 revolute joints, then a fixed flange joint).
  Joint axes, from the base: z, y, z, y, z, y, z. All joint frames are axis-aligned with
  arm7_link_0 at q = 0, where the arm points straight up.
  Link lengths: base to shoulder (joint 2) 0.34 m, shoulder to elbow (joint 4) 0.40 m,
  elbow to wrist (joint 6) 0.40 m, wrist to flange 0.126 m.
  arm7_link_ee at q = 0: (0, 0, 1.266) in arm7_link_0.
  Joint axis heights above arm7_link_0 at q = 0:
    j1 0.15, j2 0.34, j3 0.54, j4 0.74, j5 0.94, j6 1.14, j7 1.221, flange 1.266.
  Limits: +-170 deg (j1, j3, j5), +-120 deg (j2, j4, j6), +-175 deg (j7).

  Geometry is made of primitives only (cylinders and spheres); each <visual> equals its <collision>.
-->
<robot name="arm7">

  <!-- ============================== links ============================== -->

  <link name="arm7_link_0">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.02188" ixy="0" ixz="0" iyy="0.02188" iyz="0" izz="0.025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.15"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.15"/>
      </geometry>
    </collision>
  </link>

  <link name="arm7_link_1">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.01973" ixy="0" ixz="0" iyy="0.01973" iyz="0" izz="0.0128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.08" length="0.2"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.08" length="0.2"/>
      </geometry>
    </collision>
  </link>

  <link name="arm7_link_2">
    <inertial>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.01823" ixy="0" ixz="0" iyy="0.01823" iyz="0" izz="0.0098"/>
    </inertial>
    <!-- shoulder joint housing -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.08"/>
      </geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.07" length="0.2"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.08"/>
      </geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.07" length="0.2"/>
      </geometry>
    </collision>
  </link>

  <link name="arm7_link_3">
    <inertial>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.0147" ixy="0" ixz="0" iyy="0.0147" iyz="0" izz="0.00735"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.07" length="0.21"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.07" length="0.21"/>
      </geometry>
    </collision>
  </link>

  <link name="arm7_link_4">
    <inertial>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.01143" ixy="0" ixz="0" iyy="0.01143" iyz="0" izz="0.00486"/>
    </inertial>
    <!-- elbow joint housing -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.07"/>
      </geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.2"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.07"/>
      </geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.2"/>
      </geometry>
    </collision>
  </link>

  <link name="arm7_link_5">
    <inertial>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.007777" ixy="0" ixz="0" iyy="0.007777" iyz="0" izz="0.00306"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.21"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.21"/>
      </geometry>
    </collision>
  </link>

  <link name="arm7_link_6">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.002109" ixy="0" ixz="0" iyy="0.002109" iyz="0" izz="0.00225"/>
    </inertial>
    <!-- wrist joint housing -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.06"/>
      </geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.0405" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.081"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.06"/>
      </geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.0405" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.081"/>
      </geometry>
    </collision>
  </link>

  <link name="arm7_link_7">
    <inertial>
      <origin xyz="0 0 0.0175" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002275" ixy="0" ixz="0" iyy="0.0002275" iyz="0" izz="0.0003037"/>
    </inertial>
    <!-- flange -->
    <visual>
      <origin xyz="0 0 0.0175" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.055"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0175" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.055"/>
      </geometry>
    </collision>
  </link>

  <!-- flange frame, z along the flange normal -->
  <link name="arm7_link_ee"/>

  <!-- ============================== joints ============================= -->

  <joint name="arm7_joint_1" type="revolute">
    <parent link="arm7_link_0"/>
    <child link="arm7_link_1"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176.0" velocity="1.71"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>

  <joint name="arm7_joint_2" type="revolute">
    <parent link="arm7_link_1"/>
    <child link="arm7_link_2"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176.0" velocity="1.71"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>

  <joint name="arm7_joint_3" type="revolute">
    <parent link="arm7_link_2"/>
    <child link="arm7_link_3"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110.0" velocity="1.75"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>

  <joint name="arm7_joint_4" type="revolute">
    <parent link="arm7_link_3"/>
    <child link="arm7_link_4"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="110.0" velocity="2.27"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>

  <joint name="arm7_joint_5" type="revolute">
    <parent link="arm7_link_4"/>
    <child link="arm7_link_5"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110.0" velocity="2.44"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>

  <joint name="arm7_joint_6" type="revolute">
    <parent link="arm7_link_5"/>
    <child link="arm7_link_6"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40.0" velocity="3.14"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>

  <joint name="arm7_joint_7" type="revolute">
    <parent link="arm7_link_6"/>
    <child link="arm7_link_7"/>
    <origin xyz="0 0 0.081" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900767" upper="3.0543261909900767" effort="40.0" velocity="3.14"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>

  <joint name="arm7_joint_ee" type="fixed">
    <parent link="arm7_link_7"/>
    <child link="arm7_link_ee"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>

</robot>
