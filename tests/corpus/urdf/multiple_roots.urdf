<?xml version="1.0"?>
<!-- `table` is connected to nothing: two root links. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <link name="table"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
  </joint>
</robot>
