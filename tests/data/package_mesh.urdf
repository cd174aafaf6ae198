<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- A one-joint robot whose collision mesh is given as a package:// URI (package tetra_robot,
     found under tests/data/packages through --package-path or ROS_PACKAGE_PATH). The mesh is a
     tetrahedron with 100 mm edges along the axes, scaled to metres. -->
<robot name="package_mesh">
  <link name="base_link"/>
  <link name="tetra_link">
    <collision>
      <geometry>
        <mesh filename="package://tetra_robot/meshes/tetra.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>
  <joint name="spin" type="revolute">
    <parent link="base_link"/>
    <child link="tetra_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="1" velocity="1"/>
  </joint>
</robot>
