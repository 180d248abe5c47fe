<?xml version="1.0"?>
<robot name="free_floating_servicer">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="150.0" />
      <inertia ixx="38.0" ixy="0" ixz="0" iyy="20.0" iyz="0" izz="23.0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.9 0.9 1.1" />
      </geometry>
      <material name="base_colour">
        <color rgba="0.8 0.65 0.25 1" />
      </material>
    </visual>
  </link>
  <link name="arm_mount" />
  <joint name="mount" type="fixed">
    <parent link="base" />
    <child link="arm_mount" />
    <origin xyz="0 0 0.6" rpy="0 0 0" />
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.155" rpy="0 0 0" />
      <mass value="2.71" />
      <inertia ixx="0.023" ixy="0" ixz="0" iyy="0.023" iyz="0" izz="0.005" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.155" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.065" length="0.31" />
      </geometry>
    </visual>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="arm_mount" />
    <child link="link1" />
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.96" upper="2.96" effort="176" velocity="1.9" />
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0" />
      <mass value="2.71" />
      <inertia ixx="0.024" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.024" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0" />
      <geometry>
        <box size="0.12 0.12 0.2" />
      </geometry>
      <material name="link2_colour">
        <color rgba="0.55 0.65 0.8 1" />
      </material>
    </visual>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin xyz="0 0 0.31" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2.09" upper="2.09" effort="176" velocity="1.9" />
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0" />
      <mass value="2.54" />
      <inertia ixx="0.013" ixy="0" ixz="0" iyy="0.013" iyz="0" izz="0.005" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.06" length="0.2" />
      </geometry>
    </visual>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2" />
    <child link="link3" />
    <origin xyz="0 0 0.2" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.96" upper="2.96" effort="176" velocity="1.9" />
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0" />
      <mass value="2.5" />
      <inertia ixx="0.023" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.002" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0" />
      <geometry>
        <box size="0.11 0.11 0.2" />
      </geometry>
      <material name="link4_colour">
        <color rgba="0.55 0.65 0.8 1" />
      </material>
    </visual>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3" />
    <child link="link4" />
    <origin xyz="0 0 0.2" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2.09" upper="2.09" effort="176" velocity="1.9" />
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.095" rpy="0 0 0" />
      <mass value="1.3" />
      <inertia ixx="0.023" ixy="0" ixz="0" iyy="0.022" iyz="0" izz="0.003" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.05" length="0.19" />
      </geometry>
    </visual>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4" />
    <child link="link5" />
    <origin xyz="0 0 0.2" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.96" upper="2.96" effort="176" velocity="1.9" />
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="1.57" />
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.055" />
      </geometry>
      <material name="link6_colour">
        <color rgba="0.85 0.85 0.9 1" />
      </material>
    </visual>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5" />
    <child link="link6" />
    <origin xyz="0 0 0.19" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2.09" upper="2.09" effort="176" velocity="1.9" />
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0" />
      <mass value="4.1" />
      <inertia ixx="0.024" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.024" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.039" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.045" length="0.078" />
      </geometry>
    </visual>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link6" />
    <child link="link7" />
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.96" upper="2.96" effort="176" velocity="1.9" />
  </joint>
  <link name="flange">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
      <material name="flange_colour">
        <color rgba="0.9 0.3 0.2 1" />
      </material>
    </visual>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="link7" />
    <child link="flange" />
    <origin xyz="0 0 0.078" rpy="0 0 0" />
  </joint>
</robot>
