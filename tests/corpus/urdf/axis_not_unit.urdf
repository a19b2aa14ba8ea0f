<?xml version="1.0"?>
<!-- An axis of length 2: accepted, normalised, with a warning. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
    <axis xyz="0 0 2"/>
  </joint>
</robot>
