<?xml version="1.0"?>
<!-- Found by fuzz_urdf: a joint's child renamed, so two links have no parent. urdfdom rejects
     this but leaks the links it has joined up by then; the loader refuses it first. -->
<robot name="two_trees">
  <link name="base_link"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="loose"/>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
</robot>
