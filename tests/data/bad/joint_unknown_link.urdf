<?xml version="1.0"?>
<!-- A joint whose child link is not defined (urdfdom leaks on it). -->
<robot name="unknown_link">
  <link name="base_link"/>
  <link name="link1"/>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link_one"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
</robot>
