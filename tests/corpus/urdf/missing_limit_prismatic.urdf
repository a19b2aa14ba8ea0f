<?xml version="1.0"?>
<!-- A prismatic joint without <limit>. -->
<robot name="r">
  <link name="base"/>
  <link name="slider"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/>
    <child link="slider"/>
    <axis xyz="1 0 0"/>
  </joint>
</robot>
