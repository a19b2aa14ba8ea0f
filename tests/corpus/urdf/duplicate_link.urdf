<?xml version="1.0"?>
<!-- Two links called `upper`. -->
<robot name="dup">
  <link name="base"/>
  <link name="upper"/>
  <link name="upper"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
  </joint>
</robot>
