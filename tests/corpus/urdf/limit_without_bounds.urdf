<?xml version="1.0"?>
<!-- <limit> without lower and upper: both are 0, so the joint cannot move (a warning). -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <limit effort="10" velocity="1"/>
  </joint>
</robot>
