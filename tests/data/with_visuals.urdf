<?xml version="1.0"?>
<!-- A two-link arm drawn with URDF visual primitives (box, cylinder, sphere) and colours. -->
<robot name="with_visuals">
  <link name="base">
    <visual><origin xyz="0 0 0.025"/><geometry><box size="0.2 0.2 0.05"/></geometry>
      <material name="dark"><color rgba="0.2 0.2 0.2 1"/></material></visual>
  </link>
  <joint name="j1" type="revolute">
    <origin xyz="0 0 0.05"/><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <link name="arm">
    <inertial><origin xyz="0 0 0.15"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/></inertial>
    <visual><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.03" length="0.3"/></geometry>
      <material name="blue"><color rgba="0.1 0.3 0.9 1"/></material></visual>
  </link>
  <joint name="j2" type="revolute">
    <origin xyz="0 0 0.3"/><parent link="arm"/><child link="hand"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <link name="hand">
    <inertial><origin xyz="0 0 0.05"/><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0 0 0.05"/><geometry><sphere radius="0.05"/></geometry></visual>
  </link>
</robot>
