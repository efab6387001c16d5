<?xml version="1.0"?>
<!-- engine/tests/reliability/CMakeLists.txt, case urdf.revolute_without_limits: a revolute joint without limits (urdfdom refuses it) -->
<robot name="hand">
  <link name="hand">
    <collision>
      <geometry><box size="0.1 0.04 0.02"/></geometry>
    </collision>
  </link>
  <joint name="finger_joint" type="revolute">
    <parent link="hand"/>
    <child link="finger"/>
    <origin xyz="0 0 0.01"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="finger">
    <collision>
      <geometry><box size="0.01 0.01 0.04"/></geometry>
    </collision>
  </link>
</robot>
