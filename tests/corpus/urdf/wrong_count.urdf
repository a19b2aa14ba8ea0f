<?xml version="1.0"?>
<!-- An origin with two components. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="fixed">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
