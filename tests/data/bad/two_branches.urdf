<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!--
  Valid URDF tree with two branches from the root "root":
    root -> left_joint1 -> left_link1 -> left_joint2 -> left_link2 -> left_tip_joint (fixed) -> left_tip
    root -> right_joint1 -> right_link1 -> right_joint2 -> right_link2 -> right_tip_joint (fixed) -> right_tip
  root -> left_tip and root -> right_tip are valid 2-DOF chains (tips at (0.5, 0.4, 0) and (0.5, -0.4, 0) at q = 0).
  left_tip -> right_tip is not a base-to-tip chain: the path goes up to root and down the other branch
  (a chain request with base=left_tip, tip=right_tip must be rejected or handled explicitly).
  All joints are revolute about z, limits +-pi; the branches start at y = +0.4 and y = -0.4.
-->
<robot name="two_branches">

  <link name="root">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 0.05"/>
      </geometry>
    </collision>
  </link>

  <link name="left_link1">
    <collision>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.04 0.04"/>
      </geometry>
    </collision>
  </link>

  <link name="left_link2">
    <collision>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.04 0.04"/>
      </geometry>
    </collision>
  </link>

  <link name="left_tip"/>

  <link name="right_link1">
    <collision>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.04 0.04"/>
      </geometry>
    </collision>
  </link>

  <link name="right_link2">
    <collision>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.04 0.04"/>
      </geometry>
    </collision>
  </link>

  <link name="right_tip"/>

  <joint name="left_joint1" type="revolute">
    <parent link="root"/>
    <child link="left_link1"/>
    <origin xyz="0 0.4 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="10.0" velocity="1.0"/>
  </joint>

  <joint name="left_joint2" type="revolute">
    <parent link="left_link1"/>
    <child link="left_link2"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="10.0" velocity="1.0"/>
  </joint>

  <joint name="left_tip_joint" type="fixed">
    <parent link="left_link2"/>
    <child link="left_tip"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
  </joint>

  <joint name="right_joint1" type="revolute">
    <parent link="root"/>
    <child link="right_link1"/>
    <origin xyz="0 -0.4 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="10.0" velocity="1.0"/>
  </joint>

  <joint name="right_joint2" type="revolute">
    <parent link="right_link1"/>
    <child link="right_link2"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="10.0" velocity="1.0"/>
  </joint>

  <joint name="right_tip_joint" type="fixed">
    <parent link="right_link2"/>
    <child link="right_tip"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
  </joint>

</robot>
