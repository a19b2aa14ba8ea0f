<?xml version="1.0"?>
<!-- Nested entities that expand to 10 MB: rejected before the XML parser expands them. -->
<!DOCTYPE robot [
  <!ENTITY e0 "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx">
  <!ENTITY e1 "&e0;&e0;&e0;&e0;&e0;&e0;&e0;&e0;&e0;&e0;">
  <!ENTITY e2 "&e1;&e1;&e1;&e1;&e1;&e1;&e1;&e1;&e1;&e1;">
  <!ENTITY e3 "&e2;&e2;&e2;&e2;&e2;&e2;&e2;&e2;&e2;&e2;">
  <!ENTITY e4 "&e3;&e3;&e3;&e3;&e3;&e3;&e3;&e3;&e3;&e3;">
]>
<robot name="r">
  <link name="l0&e4;"/>
  <link name="l1&e4;"/>
  <link name="l2&e4;"/>
  <link name="l3&e4;"/>
  <link name="l4&e4;"/>
  <link name="l5&e4;"/>
  <link name="l6&e4;"/>
  <link name="l7&e4;"/>
  <link name="l8&e4;"/>
  <link name="l9&e4;"/>
</robot>
