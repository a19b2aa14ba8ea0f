<?xml version="1.0"?>
<!-- <mimic> without a `joint` attribute. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
    <mimic multiplier="2"/>
  </joint>
</robot>
