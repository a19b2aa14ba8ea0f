<?xml version="1.0"?>
<!-- An entity reference whose name runs past 256 bytes with a multi-byte character across the cut (found by fuzzing: it panicked). -->
<!DOCTYPE robot [
  <!ENTITY e "&aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaé;">
]>
<robot name="r">
  <link name="base&e;"/>
</robot>
