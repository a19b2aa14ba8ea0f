<?xml version="1.0"?>
<!-- A joint whose parent and child are the same link. -->
<robot name="r">
  <link name="base"/>
  <joint name="spin" type="continuous">
    <parent link="base"/>
    <child link="base"/>
  </joint>
</robot>
