<?xml version="1.0"?>
<!-- A catching stage for the NDA Hand (limits and their reasoning in
     docs/nda_arm.md): two linear-motor stages that carry the hand across the
     catch plane (y, then z) and a wrist roll about the flight axis x. At q_a = 0
     the palm sits where the fixed hand of the seed stands (the world origin).
     The hand itself is not described here: the last joint's child, "palm", is
     the root link of nda_hand.urdf, and ndacatch composes the two files
     (HandModel::from_arm_and_hand_files, ndacatch.ArmHand.default()). -->
<robot name="nda_arm">
  <link name="arm_base"/>
  <joint name="arm_y" type="prismatic">
    <parent link="arm_base"/>
    <child link="arm_y_carriage"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.15" upper="0.15" effort="200" velocity="3"/>
  </joint>
  <link name="arm_y_carriage">
    <inertial>
      <origin xyz="-0.12 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="arm_z" type="prismatic">
    <parent link="arm_y_carriage"/>
    <child link="arm_z_carriage"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.10" upper="0.10" effort="200" velocity="3"/>
  </joint>
  <link name="arm_z_carriage">
    <inertial>
      <origin xyz="-0.09 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="arm_roll" type="revolute">
    <parent link="arm_z_carriage"/>
    <child link="arm_wrist"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5708" upper="1.5708" effort="6" velocity="10"/>
  </joint>
  <link name="arm_wrist">
    <inertial>
      <origin xyz="-0.045 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00006" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <collision>
      <origin xyz="-0.045 0 0" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.02" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="arm_flange" type="fixed">
    <parent link="arm_wrist"/>
    <child link="palm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
