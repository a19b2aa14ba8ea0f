<?xml version="1.0"?>
<!-- A robot with no links. -->
<robot name="nothing">
</robot>
