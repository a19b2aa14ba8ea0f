<?xml version="1.0"?>
<!-- A joint without <parent>. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="continuous">
    <child link="upper"/>
  </joint>
</robot>
