<?xml version="1.0"?>
<!-- An SDFormat file is not URDF. -->
<sdf version="1.6">
  <model name="r">
    <link name="base"/>
  </model>
</sdf>
