<?xml version="1.0"?>
<!-- A <link> without a name. -->
<robot name="r">
  <link name="base"/>
  <link/>
</robot>
