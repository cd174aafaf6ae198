<?xml version="1.0"?>
<!-- A two-link arm whose visual meshes are COLLADA cubes with a checker texture (magenta and
     orange), one written as COLLADA 1.4 and one as 1.5: the viewer's texture tests. -->
<robot name="textured_arm">
  <link name="base_link">
    <visual>
      <geometry><mesh filename="meshes/cube.dae" scale="0.4 0.4 0.2"/></geometry>
      <origin xyz="0 0 0.1"/>
    </visual>
  </link>
  <link name="arm_link">
    <visual>
      <geometry><mesh filename="meshes/cube_1_5.dae" scale="0.2 0.2 0.6"/></geometry>
      <origin xyz="0 0 0.3"/>
    </visual>
  </link>
  <link name="tool_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="arm_link"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="10" velocity="1"/>
  </joint>
  <joint name="tool" type="fixed">
    <parent link="arm_link"/>
    <child link="tool_link"/>
    <origin xyz="0 0 0.6"/>
  </joint>
</robot>
