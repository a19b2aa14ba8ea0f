<?xml version="1.0"?>
<!-- A joint that mimics a fixed joint. -->
<robot name="r">
  <link name="base"/>
  <link name="mount"/>
  <link name="upper"/>
  <joint name="mount_joint" type="fixed">
    <parent link="base"/>
    <child link="mount"/>
  </joint>
  <joint name="shoulder" type="continuous">
    <parent link="mount"/>
    <child link="upper"/>
    <mimic joint="mount_joint"/>
  </joint>
</robot>
