<?xml version="1.0"?>
<!-- Two joints called `shoulder`. -->
<robot name="dup">
  <link name="base"/>
  <link name="upper"/>
  <link name="fore"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
  </joint>
  <joint name="shoulder" type="continuous">
    <parent link="upper"/>
    <child link="fore"/>
  </joint>
</robot>
