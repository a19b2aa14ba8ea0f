<?xml version="1.0"?>
<!-- A zero quaternion is not a rotation. -->
<robot name="r" version="1.1">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="fixed">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 1" quat_xyzw="0 0 0 0"/>
  </joint>
</robot>
