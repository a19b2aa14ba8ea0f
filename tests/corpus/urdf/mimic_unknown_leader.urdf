<?xml version="1.0"?>
<!-- The mimic leader `fnger` is a typo of `finger`. -->
<robot name="gripper">
  <link name="palm"/>
  <link name="left"/>
  <link name="right"/>
  <joint name="finger" type="prismatic">
    <parent link="palm"/>
    <child link="left"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.1"/>
  </joint>
  <joint name="finger_mirror" type="prismatic">
    <parent link="palm"/>
    <child link="right"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.1"/>
    <mimic joint="fnger"/>
  </joint>
</robot>
