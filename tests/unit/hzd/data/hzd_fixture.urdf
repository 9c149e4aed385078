<?xml version="1.0"?>
<!-- Test fixture for libs/hzd: a 14-DOF biped with the steering paper's masses (Table 2) and
     thigh = shin = 0.392 m (Table 1); 3-DOF hips (yaw, roll, pitch) and ankles (pitch, roll, yaw),
     1-DOF knees. Hip spacing 0.19 m, ankle height 0.05925 m, box foot 0.207 x 0.10 m. Inertias
     are those of cylinders / boxes of the link sizes. Not the adult robot of config/robots/adult:
     only a fixture for the unit tests (every joint frame aligned with the torso at q = 0). -->
<robot name="hzd_fixture">
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.185" rpy="0 0 0"/>
      <mass value="24.97"/>
      <inertia ixx="0.52" ixy="0" ixz="0" iyy="0.416" iyz="0" izz="0.27"/>
    </inertial>
  </link>
  <link name="left_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="left_hip_yaw" type="revolute">
    <parent link="torso"/>
    <child link="left_hip_yaw_link"/>
    <origin xyz="0 0.095 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="left_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="left_hip_roll" type="revolute">
    <parent link="left_hip_yaw_link"/>
    <child link="left_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="left_thigh">
    <inertial>
      <origin xyz="0 0 -0.196" rpy="0 0 0"/>
      <mass value="5.025"/>
      <inertia ixx="0.0675" ixy="0" ixz="0" iyy="0.0675" iyz="0" izz="0.00628"/>
    </inertial>
  </link>
  <joint name="left_hip_pitch" type="revolute">
    <parent link="left_hip_roll_link"/>
    <child link="left_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="left_shin">
    <inertial>
      <origin xyz="0 0 -0.196" rpy="0 0 0"/>
      <mass value="2.188"/>
      <inertia ixx="0.0289" ixy="0" ixz="0" iyy="0.0289" iyz="0" izz="0.00175"/>
    </inertial>
  </link>
  <joint name="left_knee_pitch" type="revolute">
    <parent link="left_thigh"/>
    <child link="left_shin"/>
    <origin xyz="0 0 -0.392" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="left_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="left_ankle_pitch" type="revolute">
    <parent link="left_shin"/>
    <child link="left_ankle_pitch_link"/>
    <origin xyz="0 0 -0.392" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="left_ankle_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="left_ankle_roll" type="revolute">
    <parent link="left_ankle_pitch_link"/>
    <child link="left_ankle_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="left_foot">
    <inertial>
      <origin xyz="0.0335 0 -0.03" rpy="0 0 0"/>
      <mass value="0.678"/>
      <inertia ixx="0.00077" ixy="0" ixz="0" iyy="0.00262" iyz="0" izz="0.00298"/>
    </inertial>
  </link>
  <joint name="left_ankle_yaw" type="revolute">
    <parent link="left_ankle_roll_link"/>
    <child link="left_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="right_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="right_hip_yaw" type="revolute">
    <parent link="torso"/>
    <child link="right_hip_yaw_link"/>
    <origin xyz="0 -0.095 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="right_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="right_hip_roll" type="revolute">
    <parent link="right_hip_yaw_link"/>
    <child link="right_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="right_thigh">
    <inertial>
      <origin xyz="0 0 -0.196" rpy="0 0 0"/>
      <mass value="5.025"/>
      <inertia ixx="0.0675" ixy="0" ixz="0" iyy="0.0675" iyz="0" izz="0.00628"/>
    </inertial>
  </link>
  <joint name="right_hip_pitch" type="revolute">
    <parent link="right_hip_roll_link"/>
    <child link="right_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="right_shin">
    <inertial>
      <origin xyz="0 0 -0.196" rpy="0 0 0"/>
      <mass value="2.188"/>
      <inertia ixx="0.0289" ixy="0" ixz="0" iyy="0.0289" iyz="0" izz="0.00175"/>
    </inertial>
  </link>
  <joint name="right_knee_pitch" type="revolute">
    <parent link="right_thigh"/>
    <child link="right_shin"/>
    <origin xyz="0 0 -0.392" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="right_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="right_ankle_pitch" type="revolute">
    <parent link="right_shin"/>
    <child link="right_ankle_pitch_link"/>
    <origin xyz="0 0 -0.392" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="right_ankle_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="right_ankle_roll" type="revolute">
    <parent link="right_ankle_pitch_link"/>
    <child link="right_ankle_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
  <link name="right_foot">
    <inertial>
      <origin xyz="0.0335 0 -0.03" rpy="0 0 0"/>
      <mass value="0.678"/>
      <inertia ixx="0.00077" ixy="0" ixz="0" iyy="0.00262" iyz="0" izz="0.00298"/>
    </inertial>
  </link>
  <joint name="right_ankle_yaw" type="revolute">
    <parent link="right_ankle_roll_link"/>
    <child link="right_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="300" velocity="10"/>
  </joint>
</robot>
