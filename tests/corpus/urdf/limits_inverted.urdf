<?xml version="1.0"?>
<!-- lower > upper. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <axis xyz="0 0 1"/>
    <limit lower="2" upper="-2" effort="10" velocity="1"/>
  </joint>
</robot>
