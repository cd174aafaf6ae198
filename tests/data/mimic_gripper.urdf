<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!--
  Test robot: planar 2R arm with a gripper whose fingers are mimic joints, all joints about z.
  joint1 at the base_link origin; joint2 1.0 m along x of link1; palm 0.5 m along x of link2;
  gripper_tcp 0.15 m along x of the palm (the tool frame).
  finger_joint (actuated, [0, 0.5]) 0.1 m along x of the palm, left_finger 0.2 m long;
  left_tip_joint mimics finger_joint with multiplier -2, offset 0.1, 0.2 m along x of left_finger;
  left_tip_frame 0.1 m beyond it.
  right_finger_joint (axis -z) mimics finger_joint with multiplier 1, 0.1 m along x of the palm;
  right_finger_tip 0.2 m along x of right_finger.
  FK to left_tip_frame with q = (q1, q2, q3): headings a = q1, b = q1 + q2, c = b + q3,
  d = c - 2 q3 + 0.1; position (cos a, sin a) + 0.6 (cos b, sin b) + 0.2 (cos c, sin c)
  + 0.1 (cos d, sin d); yaw d.
-->
<robot name="mimic_gripper">
  <link name="base_link"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="palm">
    <collision>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 0.04"/>
      </geometry>
    </collision>
  </link>
  <link name="gripper_tcp"/>
  <link name="left_finger"/>
  <link name="left_finger_tip"/>
  <link name="left_tip_frame"/>
  <link name="right_finger"/>
  <link name="right_finger_tip"/>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="10.0" velocity="1.0"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1.0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="10.0" velocity="1.0"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="link2"/>
    <child link="palm"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="tcp_joint" type="fixed">
    <parent link="palm"/>
    <child link="gripper_tcp"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="finger_joint" type="revolute">
    <parent link="palm"/>
    <child link="left_finger"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.5" effort="1.0" velocity="1.0"/>
  </joint>
  <joint name="left_tip_joint" type="revolute">
    <parent link="left_finger"/>
    <child link="left_finger_tip"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.0" effort="1.0" velocity="1.0"/>
    <mimic joint="finger_joint" multiplier="-2" offset="0.1"/>
  </joint>
  <joint name="left_tip_frame_joint" type="fixed">
    <parent link="left_finger_tip"/>
    <child link="left_tip_frame"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="right_finger_joint" type="revolute">
    <parent link="palm"/>
    <child link="right_finger"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0.0" upper="0.5" effort="1.0" velocity="1.0"/>
    <mimic joint="finger_joint" multiplier="1" offset="0"/>
  </joint>
  <joint name="right_finger_tip_joint" type="fixed">
    <parent link="right_finger"/>
    <child link="right_finger_tip"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
  </joint>
</robot>
