<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!--
  Deliberately invalid geometry: link1 has a box collision with a negative size ("-0.1 0.2 0.2").
  The XML and the tree are fine; geometry validation must reject the negative dimension.
-->
<robot name="negative_box">

  <link name="base_link"/>

  <link name="link1">
    <collision>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="-0.1 0.2 0.2"/>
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

  <joint name="tip_joint" type="fixed">
    <parent link="link1"/>
    <child link="tip"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>

</robot>
