<?xml version="1.0"?>
<!-- <link> is never closed. -->
<robot name="r">
  <link name="base">
  <link name="upper"/>
</robot>
