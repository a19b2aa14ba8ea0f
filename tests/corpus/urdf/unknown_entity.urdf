<?xml version="1.0"?>
<!-- A bare `&` in an attribute. -->
<robot name="r&d">
  <link name="base"/>
</robot>
