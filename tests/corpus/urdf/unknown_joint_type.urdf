<?xml version="1.0"?>
<!-- `hinge` is not a URDF joint type. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="hinge">
    <parent link="base"/>
    <child link="upper"/>
  </joint>
</robot>
