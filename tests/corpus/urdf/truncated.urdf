<?xml version="1.0"?>
<!-- The file stops in the middle of a joint. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child li