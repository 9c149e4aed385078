<?xml version="1.0"?>
<!-- Test-only biped (tests/unit/model): kid-robot joint names, igus-like geometry. -->
<robot name="test_biped">
  <link name="trunk">
    <inertial>
      <origin xyz="-0.012 0.001 0.09" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.012" ixy="0.0002" ixz="-0.0004" iyy="0.01" iyz="0.0001" izz="0.006"/>
    </inertial>
  </link>
  <link name="head">
    <inertial>
      <origin xyz="0.01 0 0.05" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0015"/>
    </inertial>
  </link>
  <joint name="head_fixed" type="fixed">
    <parent link="trunk"/>
    <child link="head"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
  </joint>
  <link name="imu">
  </link>
  <joint name="imu_fixed" type="fixed">
    <parent link="trunk"/>
    <child link="imu"/>
    <origin xyz="-0.01 0 0.05" rpy="0 0 0.1"/>
  </joint>
  <link name="left_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.10769999999999999"/>
      <inertia ixx="0.0002" ixy="1e-05" ixz="2e-05" iyy="0.0002" iyz="-1e-05" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="left_hip_yaw" type="revolute">
    <parent link="trunk"/>
    <child link="left_hip_yaw_link"/>
    <origin xyz="-0.02025 0.055 -0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="6"/>
  </joint>
  <link name="left_hip_link">
    <inertial>
      <origin xyz="0.0 -0.005 0.0" rpy="0 0 0"/>
      <mass value="0.359"/>
      <inertia ixx="0.0003" ixy="1e-05" ixz="2e-05" iyy="0.0003" iyz="-1e-05" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="left_hip_roll" type="revolute">
    <parent link="left_hip_yaw_link"/>
    <child link="left_hip_link"/>
    <origin xyz="0 0 -0.0438" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="10" velocity="6"/>
  </joint>
  <link name="left_thigh">
    <inertial>
      <origin xyz="0.003 0.002 -0.09" rpy="0 0 0"/>
      <mass value="0.383"/>
      <inertia ixx="0.0022" ixy="1e-05" ixz="2e-05" iyy="0.0021" iyz="-1e-05" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="left_hip_pitch" type="revolute">
    <parent link="left_hip_link"/>
    <child link="left_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="1.0" effort="10" velocity="6"/>
  </joint>
  <link name="left_shank">
    <inertial>
      <origin xyz="-0.004 0.001 -0.1" rpy="0 0 0"/>
      <mass value="0.205"/>
      <inertia ixx="0.001" ixy="1e-05" ixz="2e-05" iyy="0.001" iyz="-1e-05" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="left_knee_pitch" type="revolute">
    <parent link="left_thigh"/>
    <child link="left_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.6" effort="10" velocity="6"/>
  </joint>
  <link name="left_ankle_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.358"/>
      <inertia ixx="0.0003" ixy="1e-05" ixz="2e-05" iyy="0.0003" iyz="-1e-05" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="left_ankle_pitch" type="revolute">
    <parent link="left_shank"/>
    <child link="left_ankle_link"/>
    <origin xyz="0.0055 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="6"/>
  </joint>
  <link name="left_foot">
    <inertial>
      <origin xyz="0.01 0.0 -0.03" rpy="0 0 0"/>
      <mass value="0.149"/>
      <inertia ixx="0.0002" ixy="1e-05" ixz="2e-05" iyy="0.0006" iyz="-1e-05" izz="0.0007"/>
    </inertial>
  </link>
  <joint name="left_ankle_roll" type="revolute">
    <parent link="left_ankle_link"/>
    <child link="left_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="10" velocity="6"/>
  </joint>
  <link name="left_shoulder_link">
    <inertial>
      <origin xyz="0 0.01 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="left_shoulder_pitch" type="revolute">
    <parent link="trunk"/>
    <child link="left_shoulder_link"/>
    <origin xyz="-0.0205 0.0745 0.1075" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="3.0" effort="5" velocity="6"/>
  </joint>
  <link name="left_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="0.258"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="left_shoulder_roll" type="revolute">
    <parent link="left_shoulder_link"/>
    <child link="left_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="1.6" effort="5" velocity="6"/>
  </joint>
  <link name="left_lower_arm">
    <inertial>
      <origin xyz="0.0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.235"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="left_elbow_pitch" type="revolute">
    <parent link="left_upper_arm"/>
    <child link="left_lower_arm"/>
    <origin xyz="0 0 -0.159" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="0.0" effort="5" velocity="6"/>
  </joint>
  <link name="right_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.10769999999999999"/>
      <inertia ixx="0.0002" ixy="-1e-05" ixz="2e-05" iyy="0.0002" iyz="1e-05" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="right_hip_yaw" type="revolute">
    <parent link="trunk"/>
    <child link="right_hip_yaw_link"/>
    <origin xyz="-0.02025 -0.055 -0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="6"/>
  </joint>
  <link name="right_hip_link">
    <inertial>
      <origin xyz="0.0 0.005 0.0" rpy="0 0 0"/>
      <mass value="0.359"/>
      <inertia ixx="0.0003" ixy="-1e-05" ixz="2e-05" iyy="0.0003" iyz="1e-05" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="right_hip_roll" type="revolute">
    <parent link="right_hip_yaw_link"/>
    <child link="right_hip_link"/>
    <origin xyz="0 0 -0.0438" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="10" velocity="6"/>
  </joint>
  <link name="right_thigh">
    <inertial>
      <origin xyz="0.003 -0.002 -0.09" rpy="0 0 0"/>
      <mass value="0.383"/>
      <inertia ixx="0.0022" ixy="-1e-05" ixz="2e-05" iyy="0.0021" iyz="1e-05" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="right_hip_pitch" type="revolute">
    <parent link="right_hip_link"/>
    <child link="right_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="1.0" effort="10" velocity="6"/>
  </joint>
  <link name="right_shank">
    <inertial>
      <origin xyz="-0.004 -0.001 -0.1" rpy="0 0 0"/>
      <mass value="0.205"/>
      <inertia ixx="0.001" ixy="-1e-05" ixz="2e-05" iyy="0.001" iyz="1e-05" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="right_knee_pitch" type="revolute">
    <parent link="right_thigh"/>
    <child link="right_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.6" effort="10" velocity="6"/>
  </joint>
  <link name="right_ankle_link">
    <inertial>
      <origin xyz="0.0 -0.0 0.0" rpy="0 0 0"/>
      <mass value="0.358"/>
      <inertia ixx="0.0003" ixy="-1e-05" ixz="2e-05" iyy="0.0003" iyz="1e-05" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="right_ankle_pitch" type="revolute">
    <parent link="right_shank"/>
    <child link="right_ankle_link"/>
    <origin xyz="0.0055 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="6"/>
  </joint>
  <link name="right_foot">
    <inertial>
      <origin xyz="0.01 -0.0 -0.03" rpy="0 0 0"/>
      <mass value="0.149"/>
      <inertia ixx="0.0002" ixy="-1e-05" ixz="2e-05" iyy="0.0006" iyz="1e-05" izz="0.0007"/>
    </inertial>
  </link>
  <joint name="right_ankle_roll" type="revolute">
    <parent link="right_ankle_link"/>
    <child link="right_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="10" velocity="6"/>
  </joint>
  <link name="right_shoulder_link">
    <inertial>
      <origin xyz="0 -0.01 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="right_shoulder_pitch" type="revolute">
    <parent link="trunk"/>
    <child link="right_shoulder_link"/>
    <origin xyz="-0.0205 -0.0745 0.1075" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="3.0" effort="5" velocity="6"/>
  </joint>
  <link name="right_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="0.258"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="right_shoulder_roll" type="revolute">
    <parent link="right_shoulder_link"/>
    <child link="right_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.6" upper="0.3" effort="5" velocity="6"/>
  </joint>
  <link name="right_lower_arm">
    <inertial>
      <origin xyz="0.0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.235"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="right_elbow_pitch" type="revolute">
    <parent link="right_upper_arm"/>
    <child link="right_lower_arm"/>
    <origin xyz="0 0 -0.159" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="0.0" effort="5" velocity="6"/>
  </joint>
</robot>
