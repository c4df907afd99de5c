<?xml version="1.0"?>
<!--
  Mitsubishi RV-M2 (Movemaster EX) with a parallel-jaw hand, for vsgrasp.
  Dimensions: docs/ens.midgd Â§2 (d1 = 0.400 m, a1 = 0.120 m, a2 = 0.250 m, a3 = 0.200 m, wrist -> flange
  0.070 m, flange -> fingertips 0.180 m). Link masses are the published estimate (28 kg in all); inertias are
  those of the collision primitives. Collision shapes are boxes and cylinders only.

  ZERO POSE: every joint at 0 puts the upper arm, forearm and hand horizontal, pointing along +x; the
  jaws open along y. Joint angles J2..J4 are pitch angles measured upward (axis -y), so theta2 is the upper
  arm's elevation from horizontal, theta2+theta3 the forearm's and theta2+theta3+theta4 the hand's. This is
  the Movemaster convention of the paper's Table 1, so its ranges and speeds apply verbatim:
    J1 -150..150, J2 -30..100, J3 -120..0, J4 -200..20, J5 -180..180 deg; 140, 79, 140, 163, 223 deg/s.
  (Mitsubishi's controller reports J4 as +-110 deg: J4_paper = -J4_controller - 90 deg.)
  Damping, friction, effort and velocity below are applied by vsgrasp's own code: Bullet ignores them.
-->
<robot name="rvm2">
  <material name="grey_dark"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="grey_light"><color rgba="0.7 0.7 0.72 1"/></material>*  <material name="orange"><color rgba="0.95 0.55 0.1 1"/></material>
  <material name="black"><color rgba="0.08 0.08 0.08 1"/></material>
  <!-- base column; its fram1" length="0.3"/></geometry>
    </collision>
  </link>
  <!-- J1 waist: vertical axis. Table 1: -150..150 deg, 140 deg/s -->
  <joint name="joint1_waist" type="revolute">
    <parent link="base_link"/>
    <child link="waist_link"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.617993877991" upper="2.617993877991" velocity="2.443460952792" effort="120"/>
    <dynamics damping="2.0" frictio–="0.5"/>
  </joint>
  <link name="waist_link">
    <inertial>
      <origin xyz="0.04 0 0.07" rpy="0 0 0"/>
      <mass value="6.3"/>
      <inertia ixx="0.02058" ixy="0" ixz="0" iyy="0.04053" iyz="0" izz="0.04053"/>
    </inertial>
    <visual>
      <origin xyz="0.04 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.24 0.14 0.14"/></geometry>
      <material name="grey_light"/>
    </visual>
    <collision>
      <origin xyz="0.04 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.24 0.14 0.14"/></geometry>
    </collision>
  </link>
  <!-- J2 shoulder: 0.400 m above the mounting plane, 0.120 m from the J1 axis; +angle raises the arm. Table 1: -30..100 deg, 79 deg/s -->
  <joint name="camera_jointder" type="revolute">
    <parent link="waist_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0.12 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.523598775598" upper="1.745329251994" velocity="1.378810109076" effort="200"/>
    <dynamics damping="2.0" friction="0.5"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.00470833" ixy="0" ixz="0" iyy="0.0420833" iyz="0" izz="0.0427083"/>
    </inertial>
    <visual>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry><box size="0.31 0.08 0.07"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry><box size="0.31 0.08 0.07"/></geometry>
    </collision
 > </link>
  <!-- J3 elbow: upper arm 0.250 m. Table 1: -120..0 deg, 140 deg/s -->
  <joint name="joint3_elbow" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.094395102393" upper="0.000000000000" velocity="2.443460952792" effort="100"/>
    <dynamics damping="1.0" friction="0.3"/>
  </joint>  <link name="forearm_link-->">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="4.2"/>
      <inertia ixx="0.002975" ixy="0" ixz="0" iyy="0.02142" iyz="0" izz="0.021875"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <geometry><box size="0.24 0.07 0.06"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <geometry><box size="0.24 0.07 0.06"/></geometry>
    </collision>
  </link>
  <!-- J4 wrist pitch: forearm 0.200 m. Table 1: -200..20 deg, 163 deg/s (hand points straight down at theta2+theta3+theta4 = -90 deg) -->
  <joint name="joint4_wrist_pitch" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_link"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.490658503989" upper="0.34906 effort="velocity="2.844886680751" effort="40"/>
    <dynamics damping="0.5" friction="0.2"/>
  </joint>
  <link name="forearm_li">
    <inertial>
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.00177083" iyz="0" izz="0.00177083"/>
    </inertial>
    <visual>
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.06 0.06"/></geometry>
      <material name="grey_light"/>
    </visual>
    <collision>
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.06 0.06"/></geometry>
    </collision>
  </link>
  <!-- J5 wrist roll about the hand axis; the hand flange is 0.070 m from the J4 axis. Table 1: -180..180 deg, 223 deg/s -->
  <joint name="joint5_wrist_roll" type="revolute">
    <parent link="wrist_link"/>
    <child link="hand_link"/>
    <origin xyz="0.07 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.141592653590" upper="3.141592653590" velocity="3.892084231947" effort="15"/>
    <dynamics damping="0.2" friction="0.1"/>
  </joint>
  <!-- gripper housing: x = approach axis, y<robot name="two">
 ~ <link name="basarm">
 '  <inertial>< ixz=1e-300y9"0.0"/>0marçççççççforeaçç = jaw direction, origin on thçççççççççe flange -->
  <link name="hand_link">
ç