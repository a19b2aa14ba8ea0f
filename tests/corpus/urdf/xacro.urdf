<?xml version="1.0"?>
<!-- A xacro file that was not expanded. -->
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="length" value="0.5"/>
  <link name="base"/>
</robot>
