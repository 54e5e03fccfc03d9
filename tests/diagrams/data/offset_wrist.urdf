<?xml version="1.0"?>
<!-- A 6-joint arm of no closed-form class, for the numeric IK of the IK block
     (tests/diagrams/numeric_ik_arm_test.cc, tests/systems/manipulator/ik_solver_test.cc):
     myarm.urdf with joint 5 moved 0.04 m sideways (along x of link 4), off joint 4's axis.
     Axes 4 and 5 then do not meet, so the wrist is not spherical (no OPW solution), and
     axes 2, 3, 4 are not parallel (not of the UR class). Links are myarm's: uniform solid
     cylinders along z (mass m, radius r, length h, centre of mass at h/2). -->
<robot name="offset_wrist">
  <link name="base_link"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.042" ixy="0" ixz="0" iyy="0.042" iyz="0" izz="0.009"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.0558333333" ixy="0" ixz="0" iyy="0.0558333333" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.031825" ixy="0" ixz="0" iyy="0.031825" iyz="0" izz="0.0024"/>
    </inertial>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.001709375" ixy="0" ixz="0" iyy="0.001709375" iyz="0" izz="0.00091875"/>
    </inertial>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000758333333" ixy="0" ixz="0" iyy="0.000758333333" iyz="0" izz="0.00045"/>
    </inertial>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000216666667" ixy="0" ixz="0" iyy="0.000216666667" iyz="0" izz="0.000225"/>
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" velocity="3.0" effort="150"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="3.0" velocity="3.0" effort="150"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="3.0" velocity="3.0" effort="150"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" velocity="3.0" effort="150"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.04 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="3.0" velocity="3.0" effort="150"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="j6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" velocity="3.0" effort="150"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="tool0"/>
  <joint name="tool0_joint" type="fixed">
    <parent link="link6"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
</robot>
