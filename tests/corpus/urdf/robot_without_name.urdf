<?xml version="1.0"?>
<!-- <robot> needs a name. -->
<robot>
  <link name="base"/>
</robot>
