<?xml version="1.0"?>
<!-- Two <limit> in one joint: URDF allows one, and the second was silently ignored. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
</robot>
