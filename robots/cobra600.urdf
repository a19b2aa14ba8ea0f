<?xml version="1.0"?>
<!--
  Adept (Omron) Cobra 600: a 4-axis SCARA arm, RRPR: two revolute joints about vertical axes,
  a prismatic quill along the vertical, and a revolute joint about the vertical at the tool.

  Written by us as URDF (the library's URDF example) from published parameters:
  * Kinematics: P. Corke, Robotics Toolbox for MATLAB, models/mdl_cobra600.m ("MODEL: Adept,
    Cobra600, 4DOF, standard_DH"): row 1 d = 0.387 m, a = 0.325 m; row 2 a = 0.275 m,
    alpha = pi; row 3 prismatic; row 4 revolute. qz = 0 is the arm stretched along x.
  * Limits: the eCobra 600 DH table of P. Corke, W. Jachimczyk and R. Pillat (2022-2023,
    loadCobra600Robot): joint 1 +-105 deg, joint 2 +-157.5 deg, joint 3 0 .. 0.21 m; joint 4
    rotates freely (continuous). (mdl_cobra600.m itself gives narrower "hardstop" limits,
    +-50 deg and +-88 deg.)
  * Speeds and efforts were not in our sources, so the <limit> elements leave them out (kinc
    reads them as "not given"; the URDF spec asks for them, and ROS tools may want them added).

  Frames: the joint origins are the standard-DH rows converted exactly: joint_1 at base_link,
  joint_2 at (a1, 0, d1), then the alpha = pi turn, so joint_3 slides along -z of base_link
  (down, q3 > 0 lowers the quill) and tool0 has z pointing down, as DH frame 4 does.
-->
<robot name="cobra600">
  <link name="base_link"/>
  <link name="link_1"/>
  <link name="link_2"/>
  <link name="link_3"/>
  <link name="link_4"/>
  <link name="tool0"/>

  <!-- theta1: the inner arm about the base's vertical axis -->
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.8325957145940461" upper="1.8325957145940461"/>
  </joint>

  <!-- theta2: the outer arm, a1 = 0.325 m out and d1 = 0.387 m up -->
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.325 0 0.387" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.748893571891069" upper="2.748893571891069"/>
  </joint>

  <!-- d3: the quill, a2 = 0.275 m out, its frame turned by alpha2 = pi about x (z down) -->
  <joint name="joint_3" type="prismatic">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.275 0 0" rpy="3.141592653589793 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.21"/>
  </joint>

  <!-- theta4: the tool roll about the (downward) quill axis -->
  <joint name="joint_4" type="continuous">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <!-- the tool flange, DH frame 4 -->
  <joint name="joint_4-tool0" type="fixed">
    <parent link="link_4"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
