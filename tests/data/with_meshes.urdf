<?xml version="1.0"?>
<!-- A two-link arm whose links carry visual and collision meshes, as most published URDFs do.
     The mesh files do not exist: RAPTOR ignores mesh geometry (dynamics come from <inertial>). -->
<robot name="with_meshes">
  <link name="base">
    <visual><geometry><mesh filename="package://some_description/meshes/base.stl"/></geometry></visual>
    <collision><geometry><mesh filename="package://some_description/meshes/base_collision.stl" scale="0.001 0.001 0.001"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <origin xyz="0 0 0.1"/><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <link name="arm">
    <inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0.1 0 0"/><geometry><mesh filename="file:///nowhere/arm.dae"/></geometry><material name="grey"><color rgba="0.5 0.5 0.5 1"/></material></visual>
    <collision><geometry><cylinder radius="0.03" length="0.2"/></geometry></collision>
  </link>
  <joint name="j2" type="revolute">
    <origin xyz="0.2 0 0"/><parent link="arm"/><child link="forearm"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <link name="forearm">
    <inertial><origin xyz="0.1 0 0"/><mass value="0.5"/><inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/></inertial>
    <visual><geometry><mesh filename="package://some_description/meshes/forearm.stl"/></geometry></visual>
  </link>
</robot>
