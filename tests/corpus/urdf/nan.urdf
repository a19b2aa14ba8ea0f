<?xml version="1.0"?>
<!-- NaN in an origin. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="fixed">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 NaN 0"/>
  </joint>
</robot>
