<?xml version="1.0"?>
<!-- `tip` is the child of two joints (a closed loop). -->
<robot name="r">
  <link name="base"/>
  <link name="left"/>
  <link name="tip"/>
  <joint name="to_left" type="fixed">
    <parent link="base"/>
    <child link="left"/>
  </joint>
  <joint name="left_tip" type="continuous">
    <parent link="left"/>
    <child link="tip"/>
  </joint>
  <joint name="base_tip" type="continuous">
    <parent link="base"/>
    <child link="tip"/>
  </joint>
</robot>
