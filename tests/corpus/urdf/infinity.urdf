<?xml version="1.0"?>
<!-- An infinite roll angle. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="fixed">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0" rpy="inf 0 0"/>
  </joint>
</robot>
