<?xml version="1.0"?>
<!-- A small test robot: a box body (mesh), two 2-joint legs with fixed feet, an arm on a
     continuous shoulder, and a wheel declared revolute with no position limits. -->
<robot name="walker">
  <link name="body">
    <inertial><mass value="10"/><origin xyz="0 0 0"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="package://nspg_test/meshes/cube.stl" scale="0.4 0.3 0.2"/></geometry></collision>
  </link>
  <joint name="l_hip" type="revolute">
    <parent link="body"/><child link="l_thigh"/><origin xyz="0 0.1 -0.1"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="5"/>
  </joint>
  <link name="l_thigh">
    <inertial><mass value="2"/><origin xyz="0 0 -0.15"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.03" length="0.25"/></geometry></collision>
  </link>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/><child link="l_shin"/><origin xyz="0 0 -0.3"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="2.5" effort="50" velocity="6"/>
  </joint>
  <link name="l_shin">
    <inertial><mass value="1.5"/><origin xyz="0 0 -0.15"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.025" length="0.25"/></geometry></collision>
  </link>
  <joint name="l_ankle" type="fixed"><parent link="l_shin"/><child link="l_foot"/><origin xyz="0 0 -0.3"/></joint>
  <link name="l_foot">
    <inertial><mass value="0.5"/><origin xyz="0 0 0"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0.02 0 0.01"/><geometry><box size="0.12 0.06 0.02"/></geometry></collision>
  </link>
  <joint name="r_hip" type="revolute">
    <parent link="body"/><child link="r_thigh"/><origin xyz="0 -0.1 -0.1"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="5"/>
  </joint>
  <link name="r_thigh">
    <inertial><mass value="2"/><origin xyz="0 0 -0.15"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.03" length="0.25"/></geometry></collision>
  </link>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/><child link="r_shin"/><origin xyz="0 0 -0.3"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="2.5" effort="50" velocity="6"/>
  </joint>
  <link name="r_shin">
    <inertial><mass value="1.5"/><origin xyz="0 0 -0.15"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.025" length="0.25"/></geometry></collision>
  </link>
  <joint name="r_ankle" type="fixed"><parent link="r_shin"/><child link="r_foot"/><origin xyz="0 0 -0.3"/></joint>
  <link name="r_foot">
    <inertial><mass value="0.5"/><origin xyz="0 0 0"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0.02 0 0.01"/><geometry><box size="0.12 0.06 0.02"/></geometry></collision>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="body"/><child link="arm"/><origin xyz="0.1 0.2 0.05"/><axis xyz="0 1 0"/>
    <limit effort="20" velocity="4"/>
  </joint>
  <link name="arm">
    <inertial><mass value="1"/><origin xyz="0 0 -0.12"/><inertia ixx="0.005" iyy="0.005" izz="0.005" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.12"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="wheel_joint" type="revolute">
    <parent link="arm"/><child link="wheel"/><origin xyz="0 0 -0.25"/><axis xyz="0 0 1"/>
    <limit effort="5" velocity="10"/>
  </joint>
  <link name="wheel">
    <inertial><mass value="0.3"/><origin xyz="0 0 0"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><cylinder radius="0.05" length="0.02"/></geometry></collision>
  </link>
</robot>
