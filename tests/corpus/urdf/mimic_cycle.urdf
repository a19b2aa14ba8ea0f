<?xml version="1.0"?>
<!-- Two joints that mimic each other. -->
<robot name="gripper">
  <link name="palm"/>
  <link name="left"/>
  <link name="right"/>
  <joint name="left_finger" type="continuous">
    <parent link="palm"/>
    <child link="left"/>
    <mimic joint="right_finger"/>
  </joint>
  <joint name="right_finger" type="continuous">
    <parent link="palm"/>
    <child link="right"/>
    <mimic joint="left_finger" multiplier="-1"/>
  </joint>
</robot>
