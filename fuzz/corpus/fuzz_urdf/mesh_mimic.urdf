<robot name="m">
  <link name="a"><collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><mesh filename="meshes/unit_cube.stl" scale="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="b"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="c"><visual><geometry><cylinder radius="0.02" length="0.3"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.2" rpy="0 1.57 0"/><axis xyz="0 0 1"/><limit lower="-3.14" upper="3.14" effort="1" velocity="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/><limit lower="0" upper="0.5"/><mimic joint="j1" multiplier="2" offset="0.1"/></joint>
</robot>
