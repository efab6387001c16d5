<?xml version="1.0"?>
<!-- engine/tests/reliability/CMakeLists.txt, case urdf.open_mesh: the finger's mesh is open -->
<robot name="hand">
  <link name="hand">
    <collision>
      <geometry><box size="0.1 0.04 0.02"/></geometry>
    </collision>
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
      <geometry><mesh filename="package://pkg/open_cube.obj"/></geometry>
    </collision>
  </link>
</robot>
