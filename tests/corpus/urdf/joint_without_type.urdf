<?xml version="1.0"?>
<!-- A joint without a type. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder">
    <parent link="base"/>
    <child link="upper"/>
  </joint>
</robot>
