<?xml version="1.0"?>
<!--
  The high-speed hand of Sec. IV-A on its slider, holding the tweezers.
  Frames and scene: docs/frames.md (world z up, table z = 0, slider along x, tweezers in
  the plane y = 0 pointing +x and tilted down, tips closing along y).

  Sources of the numbers:
    [paper]   Senoo et al., this project's paper (Sec. IV-A): 10-DOF hand (wrist 2, index 2,
              two thumbs 3 each) on a 1-DOF slider of about 2 m/s; joints 300 rpm
              (= 31.4 rad/s); fingertip output 12 N; 5 mm-radius grain.
    [namiki]  Namiki et al., IROS 2003 (the hand's own paper, ref. [11]): finger links of
              a few cm; we use its scale, not its drawing.
    [assume]  our assumption, chosen so that the scene fits the camera of
              config/camera/camera.yaml and the home configuration (q = 0) puts the tip
              about 3.5 cm above the table, in view.

  Joint kinds (model/robot_model.hpp): every movable joint is actuated except the
  passive ones named in ModelOptions::passive (tweezers_grip, tweezers_jaw_left,
  tweezers_jaw_right), whose values come from PassiveState. Actuated order = the order
  of the joints in this file.

  Home (q = 0): palm above the grip, the thumbs hang straight down, their fingertip
  centres 11 mm either side of the plane y = 0 (8 mm tip radius + 3 mm half-width of
  the tweezers at the grip).
-->
<robot name="tweezers_hand">

  <link name="world"/>

  <!-- Slider rail, fixed to the world: 26 cm above the table, 10 cm behind the
       world origin [assume]. -->
  <joint name="world_to_rail" type="fixed">
    <parent link="world"/>
    <child link="slider_rail"/>
    <origin xyz="-0.10 0 0.26" rpy="0 0 0"/>
  </joint>
  <link name="slider_rail">
    <visual><origin xyz="0 0 0.02"/><geometry><box size="0.50 0.04 0.02"/></geometry></visual>
  </link>

  <!-- Slider: 1 DOF along x, about 2 m/s [paper]; travel 0.4 m [assume]; 200 N [assume]. -->
  <joint name="slider" type="prismatic">
    <parent link="slider_rail"/>
    <child link="slider_carriage"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.20" upper="0.20" velocity="2.0" effort="200"/>
  </joint>
  <link name="slider_carriage">
    <inertial><mass value="1.5"/><origin xyz="0 0 0"/>
      <inertia ixx="0.002" iyy="0.002" izz="0.002" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="0.08 0.06 0.03"/></geometry></visual>
  </link>

  <!-- Wrist, 2 DOF [paper]: pitch about y (moves the tip in x-z), then roll about x.
       3 cm between axes [assume]; 300 rpm [paper]; 5 N m, range +-1 rad [assume]. -->
  <joint name="wrist_pitch" type="revolute">
    <parent link="slider_carriage"/>
    <child link="wrist_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" velocity="31.4" effort="5.0"/>
  </joint>
  <link name="wrist_link">
    <inertial><mass value="0.3"/><origin xyz="0 0 -0.015"/>
      <inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.015"/><geometry><cylinder radius="0.02" length="0.03"/></geometry></visual>
  </link>

  <joint name="wrist_roll" type="revolute">
    <parent link="wrist_link"/>
    <child link="palm"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.0" velocity="31.4" effort="5.0"/>
  </joint>
  <!-- Palm: 8 x 6 x 4 cm [namiki scale]; fingers leave its lower face (z = -0.04). -->
  <link name="palm">
    <inertial><mass value="0.4"/><origin xyz="0 0 -0.02"/>
      <inertia ixx="0.0002" iyy="0.0003" izz="0.0003" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.02"/><geometry><box size="0.08 0.06 0.04"/></geometry></visual>
  </link>

  <!-- Index finger, 2 DOF flexion about y [paper]; unused by the task [paper, IV-B].
       3 cm behind the thumbs [assume]; links 45 and 35 mm [namiki scale];
       300 rpm [paper]; 1 N m = 12 N at about 8 cm [paper, derived]. -->
  <joint name="index_flex1" type="revolute">
    <parent link="palm"/>
    <child link="index_proximal"/>
    <origin xyz="-0.03 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" velocity="31.4" effort="1.0"/>
  </joint>
  <link name="index_proximal">
    <inertial><mass value="0.05"/><origin xyz="0 0 -0.0225"/>
      <inertia ixx="1e-5" iyy="1e-5" izz="2e-6" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0225"/><geometry><cylinder radius="0.008" length="0.045"/></geometry></visual>
  </link>
  <joint name="index_flex2" type="revolute">
    <parent link="index_proximal"/>
    <child link="index_distal"/>
    <origin xyz="0 0 -0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" velocity="31.4" effort="1.0"/>
  </joint>
  <link name="index_distal">
    <inertial><mass value="0.03"/><origin xyz="0 0 -0.0175"/>
      <inertia ixx="4e-6" iyy="4e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0175"/><geometry><cylinder radius="0.008" length="0.035"/></geometry></visual>
  </link>
  <!-- Hemispherical fingertip [paper, II-B], radius 8 mm [assume]: frame at its centre. -->
  <joint name="index_fingertip_joint" type="fixed">
    <parent link="index_distal"/>
    <child link="index_fingertip"/>
    <origin xyz="0 0 -0.035" rpy="0 0 0"/>
  </joint>
  <link name="index_fingertip">
    <visual><origin xyz="0 0 0"/><geometry><sphere radius="0.008"/></geometry></visual>
  </link>

  <!-- Left thumb (y > 0), 3 DOF [paper]: rotation about x (squeezes toward y = 0),
       then two flexions about y (move the grip in x-z). 2 cm ahead of the palm centre,
       11 mm off the mid-plane [assume]; links 45 and 35 mm [namiki scale]. -->
  <joint name="thumb_left_rot" type="revolute">
    <parent link="palm"/>
    <child link="thumb_left_base"/>
    <origin xyz="0.02 0.011 -0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" velocity="31.4" effort="1.0"/>
  </joint>
  <link name="thumb_left_base">
    <inertial><mass value="0.02"/><origin xyz="0 0 0"/>
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="thumb_left_flex1" type="revolute">
    <parent link="thumb_left_base"/>
    <child link="thumb_left_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" velocity="31.4" effort="1.0"/>
  </joint>
  <link name="thumb_left_proximal">
    <inertial><mass value="0.05"/><origin xyz="0 0 -0.0225"/>
      <inertia ixx="1e-5" iyy="1e-5" izz="2e-6" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0225"/><geometry><cylinder radius="0.008" length="0.045"/></geometry></visual>
  </link>
  <joint name="thumb_left_flex2" type="revolute">
    <parent link="thumb_left_proximal"/>
    <child link="thumb_left_distal"/>
    <origin xyz="0 0 -0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" velocity="31.4" effort="1.0"/>
  </joint>
  <link name="thumb_left_distal">
    <inertial><mass value="0.03"/><origin xyz="0 0 -0.0175"/>
      <inertia ixx="4e-6" iyy="4e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0175"/><geometry><cylinder radius="0.008" length="0.035"/></geometry></visual>
  </link>
  <joint name="thumb_left_fingertip_joint" type="fixed">
    <parent link="thumb_left_distal"/>
    <child link="thumb_left_fingertip"/>
    <origin xyz="0 0 -0.035" rpy="0 0 0"/>
  </joint>
  <link name="thumb_left_fingertip">
    <visual><origin xyz="0 0 0"/><geometry><sphere radius="0.008"/></geometry></visual>
  </link>

  <!-- Right thumb (y < 0): the mirror of the left one; it squeezes the tweezers against
       the left thumb and is not on the tip's chain. -->
  <joint name="thumb_right_rot" type="revolute">
    <parent link="palm"/>
    <child link="thumb_right_base"/>
    <origin xyz="0.02 -0.011 -0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" velocity="31.4" effort="1.0"/>
  </joint>
  <link name="thumb_right_base">
    <inertial><mass value="0.02"/><origin xyz="0 0 0"/>
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="thumb_right_flex1" type="revolute">
    <parent link="thumb_right_base"/>
    <child link="thumb_right_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" velocity="31.4" effort="1.0"/>
  </joint>
  <link name="thumb_right_proximal">
    <inertial><mass value="0.05"/><origin xyz="0 0 -0.0225"/>
      <inertia ixx="1e-5" iyy="1e-5" izz="2e-6" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0225"/><geometry><cylinder radius="0.008" length="0.045"/></geometry></visual>
  </link>
  <joint name="thumb_right_flex2" type="revolute">
    <parent link="thumb_right_proximal"/>
    <child link="thumb_right_distal"/>
    <origin xyz="0 0 -0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" velocity="31.4" effort="1.0"/>
  </joint>
  <link name="thumb_right_distal">
    <inertial><mass value="0.03"/><origin xyz="0 0 -0.0175"/>
      <inertia ixx="4e-6" iyy="4e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0175"/><geometry><cylinder radius="0.008" length="0.035"/></geometry></visual>
  </link>
  <joint name="thumb_right_fingertip_joint" type="fixed">
    <parent link="thumb_right_distal"/>
    <child link="thumb_right_fingertip"/>
    <origin xyz="0 0 -0.035" rpy="0 0 0"/>
  </joint>
  <link name="thumb_right_fingertip">
    <visual><origin xyz="0 0 0"/><geometry><sphere radius="0.008"/></geometry></visual>
  </link>

  <!-- The passive joint [paper, II-A]: at the left thumb's contact, axis along the grip
       normal (y), so in point contact the tweezers swing in the x-z plane. Its origin is
       on the mid-plane y = 0 (11 mm from the fingertip centre), with the tweezers
       pitched 30 deg down toward the table at grip_angle = 0 [assume]. Positive
       grip_angle pitches the tips further down. -->
  <joint name="tweezers_grip" type="revolute">
    <parent link="thumb_left_fingertip"/>
    <child link="tweezers"/>
    <origin xyz="0 -0.011 0" rpy="0 0.5235987755982988 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" velocity="100" effort="0"/>
  </joint>
  <!-- The tweezers: 120 mm long [assume: common precision tweezers], held 30 mm from the
       rear end, so the tips are 90 mm ahead of the grip; 12 g of stainless steel
       [assume], centre of mass at mid-length; slender rod inertia m L^2 / 12. The x axis
       runs along the tweezers toward the tips. -->
  <link name="tweezers">
    <inertial><mass value="0.012"/><origin xyz="0.03 0 0"/>
      <inertia ixx="1e-7" iyy="1.44e-5" izz="1.44e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="-0.015 0 0"/><geometry><box size="0.03 0.006 0.008"/></geometry></visual>
  </link>

  <!-- Jaws: each arm moves by half the tip gap along y (left +y, right -y), from 0
       (closed) to 7.5 mm (15 mm gap, docs/frames.md). The arms' small rotation about
       the rear end is neglected: the gap at the tips is what the task needs. -->
  <joint name="tweezers_jaw_left" type="prismatic">
    <parent link="tweezers"/>
    <child link="tweezers_arm_left"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.0075" velocity="1.0" effort="0"/>
  </joint>
  <link name="tweezers_arm_left">
    <visual><origin xyz="0.045 0.0005 0"/><geometry><box size="0.09 0.001 0.005"/></geometry></visual>
  </link>
  <joint name="tweezers_jaw_right" type="prismatic">
    <parent link="tweezers"/>
    <child link="tweezers_arm_right"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.0075" velocity="1.0" effort="0"/>
  </joint>
  <link name="tweezers_arm_right">
    <visual><origin xyz="0.045 -0.0005 0"/><geometry><box size="0.09 0.001 0.005"/></geometry></visual>
  </link>

  <!-- Tips. tweezers_tip is the controlled point: the extreme point of the tips on the
       centre line (where the closed tips meet); the other two are each arm's tip. -->
  <joint name="tweezers_tip_joint" type="fixed">
    <parent link="tweezers"/>
    <child link="tweezers_tip"/>
    <origin xyz="0.09 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tweezers_tip"/>
  <joint name="tweezers_tip_left_joint" type="fixed">
    <parent link="tweezers_arm_left"/>
    <child link="tweezers_tip_left"/>
    <origin xyz="0.09 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tweezers_tip_left"/>
  <joint name="tweezers_tip_right_joint" type="fixed">
    <parent link="tweezers_arm_right"/>
    <child link="tweezers_tip_right"/>
    <origin xyz="0.09 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tweezers_tip_right"/>
</robot>
