<?xml version="1.0"?>
<!-- <orgin> is a typo of <origin>: ignored, with a warning. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="fixed">
    <parent link="base"/>
    <child link="upper"/>
    <orgin xyz="0 0 1"/>
  </joint>
</robot>
