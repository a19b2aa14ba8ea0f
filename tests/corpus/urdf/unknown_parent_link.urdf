<?xml version="1.0"?>
<!-- The joint's parent `bsae` is a typo of `base`. -->
<robot name="r">
  <link name="base"/>
  <link name="upper"/>
  <joint name="shoulder" type="continuous">
    <parent link="bsae"/>
    <child link="upper"/>
  </joint>
</robot>
