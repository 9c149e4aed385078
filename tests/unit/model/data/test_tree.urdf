<?xml version="1.0"?>
<!-- Test-only branched tree with rotated origins and oblique axes (tests/unit/model). -->
<robot name="test_tree">
  <link name="base">
    <inertial>
      <origin xyz="0.01 -0.02 0.05" rpy="0.1 -0.2 0.3"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0015" izz="0.025"/>
    </inertial>
  </link>
  <link name="a1">
    <inertial>
      <origin xyz="0.05 0.01 -0.02" rpy="0.3 0.1 -0.4"/>
      <mass value="0.7"/>
      <inertia ixx="0.003" ixy="0.0003" ixz="0.0001" iyy="0.004" iyz="-0.0002" izz="0.002"/>
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="a1"/>
    <origin xyz="0.1 0.05 -0.02" rpy="0.2 -0.1 0.5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="5"/>
  </joint>
  <link name="a2">
    <inertial>
      <origin xyz="0.12 0.0 0.01" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.006"/>
    </inertial>
  </link>
  <joint name="j2" type="continuous">
    <parent link="a1"/>
    <child link="a2"/>
    <origin xyz="0.2 0.0 0.03" rpy="-0.3 0.4 0.0"/>
    <axis xyz="1 1 0"/>
  </joint>
  <link name="a2_tip">
    <inertial>
      <origin xyz="0.0 0.02 0.0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="a2_tip_fixed" type="fixed">
    <parent link="a2"/>
    <child link="a2_tip"/>
    <origin xyz="0.25 0.01 0.0" rpy="0.5 0.0 -0.2"/>
  </joint>
  <link name="a3">
    <inertial>
      <origin xyz="0.0 0.0 -0.08" rpy="0.0 0.2 0.0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="j3" type="revolute">
    <parent link="a2_tip"/>
    <child link="a3"/>
    <origin xyz="0.0 0.0 0.05" rpy="0.1 0.2 0.3"/>
    <axis xyz="0.2 -0.3 0.9"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="5"/>
  </joint>
  <link name="b1">
    <inertial>
      <origin xyz="-0.03 0.04 -0.1" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.002" ixy="0.0001" ixz="0.0" iyy="0.002" iyz="0.0002" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="k1" type="revolute">
    <parent link="base"/>
    <child link="b1"/>
    <origin xyz="-0.1 -0.08 0.0" rpy="0.0 0.3 -0.6"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="5"/>
  </joint>
  <link name="b2">
    <inertial>
      <origin xyz="0.0 -0.01 -0.12" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="k2" type="revolute">
    <parent link="b1"/>
    <child link="b2"/>
    <origin xyz="0.0 0.02 -0.2" rpy="0 0 0"/>
    <axis xyz="-1 0 0.3"/>
    <limit lower="-2" upper="2" effort="10" velocity="5"/>
  </joint>
  <link name="massless">
  </link>
  <joint name="k3" type="revolute">
    <parent link="b2"/>
    <child link="massless"/>
    <origin xyz="0.0 0.0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2" upper="2" effort="10" velocity="5"/>
  </joint>
</robot>
