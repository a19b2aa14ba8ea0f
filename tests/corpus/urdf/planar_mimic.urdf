<?xml version="1.0"?>
<!-- A planar joint cannot follow another joint. -->
<robot name="r">
  <link name="world"/>
  <link name="base"/>
  <link name="cart"/>
  <joint name="slide" type="continuous">
    <parent link="world"/>
    <child link="base"/>
  </joint>
  <joint name="plane" type="planar">
    <parent link="base"/>
    <child link="cart"/>
    <mimic joint="slide"/>
  </joint>
</robot>
