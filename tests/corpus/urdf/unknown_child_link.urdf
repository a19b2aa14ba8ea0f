<?xml version="1.0"?>
<!-- The joint's child `gripper` does not exist. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
  </joint>
  <joint name="wrist" type="fixed">
    <parent link="upper"/>
    <child link="gripper"/>
  </joint>
</robot>
