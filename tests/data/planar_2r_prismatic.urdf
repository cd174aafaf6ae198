<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!--
  Test robot: planar revolute + prismatic arm in the x-y plane of base_link.
  joint1: revolute about z at the base_link origin, limits +-pi; link1 is 0.5 m long (along x).
  joint2: prismatic along x of link1, at its end (0.5 m), range 0 .. 0.5 m.
  tip: 0.3 m along x of link2.
  FK: tip = (0.8 + d) (cos q1, sin q1, 0) with d = joint2; q = 0 gives (0.8, 0, 0), reach 0.8 .. 1.3 m.
-->
<robot name="planar_2r_prismatic">

  <link name="base_link">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.05"/>
      </geometry>
    </collision>
  </link>

  <link name="link1">
    <collision>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.4 0.06 0.06"/>
      </geometry>
    </collision>
  </link>

  <link name="link2">
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.03 0.03"/>
      </geometry>
    </collision>
  </link>

  <link name="tip"/>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="10.0" velocity="1.0"/>
  </joint>

  <joint name="joint2" type="prismatic">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="0.5" effort="100.0" velocity="0.2"/>
  </joint>

  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>

</robot>
