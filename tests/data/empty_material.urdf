<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!--
  Test robot: a one-joint arm whose global material 'Caster' has neither colour nor texture, as
  in the PR2's description. urdfdom reports it (twice: "color has no rgba", "not defined in
  file") and ignores it; the robot itself is sound.
-->
<robot name="empty_material">
  <material name="Caster">
  </material>
  <link name="base_link">
    <visual>
      <geometry>
        <cylinder radius="0.05" length="0.1"/>
      </geometry>
      <material name="Caster"/>
    </visual>
  </link>
  <link name="arm"/>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
