<?xml version="1.0"?>
<!-- A small gripper for unit.test_urdf_gripper (engine/tests/test_urdf_gripper.cpp, which
     works out where each part must come to lie): every geometry kind, a prismatic joint with
     a non-unit axis and its mimic, a revolute joint, two geometries in one link, a mirroring
     mesh scale, and a link above the root ("arm") that is no part of the gripper. -->
<robot name="test_gripper">
  <link name="arm">
    <collision><geometry><box size="1 1 1"/></geometry></collision>
  </link>
  <joint name="wrist" type="fixed">
    <parent link="arm"/>
    <child link="palm"/>
    <origin xyz="0 0 2" rpy="0.3 0.2 0.1"/>
  </joint>
  <link name="palm">
    <collision>
      <origin xyz="0 0 -0.01"/>
      <geometry><box size="0.1 0.04 0.02"/></geometry>
    </collision>
    <visual>
      <geometry><sphere radius="0.01"/></geometry>
    </visual>
  </link>
  <joint name="left_joint" type="prismatic">
    <parent link="palm"/>
    <child link="left"/>
    <axis xyz="2 0 0"/>
    <limit lower="0" upper="0.05" effort="1" velocity="1"/>
  </joint>
  <link name="left">
    <collision>
      <origin xyz="0.005 0 0.02"/>
      <geometry><mesh filename="package://test_meshes/cube.obj" scale="0.1 0.2 0.4"/></geometry>
    </collision>
  </link>
  <joint name="right_joint" type="prismatic">
    <parent link="palm"/>
    <child link="right"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.05" upper="0" effort="1" velocity="1"/>
    <mimic joint="left_joint" multiplier="-1" offset="0"/>
  </joint>
  <link name="right">
    <collision>
      <origin xyz="-0.005 0 0.02"/>
      <geometry><cylinder radius="0.005" length="0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.035 0 0.05"/>
      <geometry><mesh filename="../objects/cube.obj" scale="-0.04 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="tip_joint" type="revolute">
    <parent link="left"/>
    <child link="tip"/>
    <origin xyz="0.005 0 0.04"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <link name="tip">
    <collision>
      <origin xyz="0 0 0.01"/>
      <geometry><box size="0.002 0.004 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.02"/>
      <geometry><sphere radius="0.003"/></geometry>
    </collision>
  </link>
</robot>
