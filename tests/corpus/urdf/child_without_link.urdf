<?xml version="1.0"?>
<!-- <child> without a `link` attribute. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child name="upper"/>
  </joint>
</robot>
