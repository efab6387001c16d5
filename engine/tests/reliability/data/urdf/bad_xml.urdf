<?xml version="1.0"?>
<!-- engine/tests/reliability/CMakeLists.txt, case urdf.bad_xml: the hand's <collision> left open: its </link> (line 8) does not close it (not well-formed XML) -->
<robot name="hand">
  <link name="hand">
    <collision>
      <geometry><box size="0.1 0.04 0.02"/></geometry>
    <collision>
  </link>
  <joint name="finger_joint" type="prismatic">
    <parent link="hand"/>
    <child link="finger"/>
    <origin xyz="0 0 0.01"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/>
  </joint>
  <link name="finger">
    <collision>
      <geometry><box size="0.01 0.01 0.04"/></geometry>
    <collision>
  </link>
</robot>
