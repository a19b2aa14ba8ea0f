<?xml version="1.0"?>
<!-- A number beyond the range of a 64-bit float. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <limit lower="-1e400" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
