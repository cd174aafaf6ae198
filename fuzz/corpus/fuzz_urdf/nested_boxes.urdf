<?xml version="1.0"?>
<!-- Test robot: a 0.3 m box (base_link) and a 0.05 m box (inner) on a slide that can bury the
     small box entirely inside the large one. Both boxes are the closed mesh meshes/unit_cube.stl,
     scaled. -->
<robot name="nested_boxes">
  <link name="base_link">
    <collision>
      <geometry><mesh filename="meshes/unit_cube.stl" scale="0.3 0.3 0.3"/></geometry>
    </collision>
  </link>
  <link name="carriage"/>
  <link name="inner">
    <collision>
      <geometry><mesh filename="meshes/unit_cube.stl" scale="0.05 0.05 0.05"/></geometry>
    </collision>
  </link>
  <joint name="turn" type="revolute">
    <parent link="base_link"/>
    <child link="carriage"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="1" velocity="1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="carriage"/>
    <child link="inner"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
