<?xml version="1.0"?>
<!-- `revolut` is a typo of `revolute`. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="revolut">
    <parent link="base"/>
    <child link="upper"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
