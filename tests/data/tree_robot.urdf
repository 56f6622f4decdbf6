<?xml version="1.0"?>
<!-- A small tree-shaped test robot: a tilted revolute axis, a prismatic joint, a fixed joint in
     the middle of a chain (its link's inertia is lumped into the parent body), a second branch
     with a continuous joint, and joint dynamics. -->
<robot name="tree_robot">
  <link name="base">
    <inertial><origin xyz="0 0 0.05"/><mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="tilted" type="revolute">
    <origin xyz="0.1 0 0.2" rpy="0.3 -0.2 0.5"/>
    <parent link="base"/><child link="upper"/>
    <axis xyz="1 1 1"/>
    <limit lower="-2" upper="1.5" effort="20" velocity="2"/>
    <dynamics damping="0.3" friction="0.1"/>
  </joint>
  <link name="upper">
    <inertial><origin xyz="0 0.1 0" rpy="0.1 0.2 0.3"/><mass value="1.5"/>
      <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.015" iyz="0.002" izz="0.01"/></inertial>
  </link>
  <joint name="weld" type="fixed">
    <origin xyz="0 0.3 0" rpy="0 0 1.5707963267948966"/>
    <parent link="upper"/><child link="welded"/>
  </joint>
  <link name="welded">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="slider" type="prismatic">
    <origin xyz="0.2 0 0" rpy="0 1.0 0"/>
    <parent link="welded"/><child link="carriage"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-0.1" upper="0.4" effort="100" velocity="0.5"/>
  </joint>
  <link name="carriage">
    <inertial><origin xyz="0 0 0.02"/><mass value="0.8"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <origin xyz="0 0 0.1"/>
    <parent link="carriage"/><child link="tip"/>
  </joint>
  <link name="tip"/>
  <joint name="branch" type="continuous">
    <origin xyz="-0.1 0 0.1" rpy="1.5707963267948966 0 0"/>
    <parent link="base"/><child link="side"/>
    <axis xyz="0 0 1"/>
    <limit effort="5" velocity="3"/>
  </joint>
  <link name="side">
    <inertial><origin xyz="0 0 0.15"/><mass value="0.7"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>
