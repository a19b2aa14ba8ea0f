<?xml version="1.0"?>
<!-- A xacro expression left in a number. -->
<robot name="arm">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="fixed">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 ${length}"/>
  </joint>
</robot>
