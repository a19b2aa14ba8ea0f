<?xml version="1.0"?>
<!-- A unit suffix on a limit. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <limit lower="-1.5" upper="1.5rad" effort="10" velocity="1"/>
  </joint>
</robot>
