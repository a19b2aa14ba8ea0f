<?xml version="1.0"?>
<!-- A stray word after the three numbers. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="fixed">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="1 2 3 foo"/>
  </joint>
</robot>
