<?xml version="1.0"?>
<!-- A fixed joint that has a <mimic>. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <link name="tool"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="upper"/>
    <child link="tool"/>
    <mimic joint="shoulder"/>
  </joint>
</robot>
