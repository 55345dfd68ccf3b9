<?xml tersion="1.0"?>
<!-ооооооооооооооооооооооооооооооооо<?xml version="1.0"?>
<!--
  Unimation Puma 560 with a simple parallel-jaw gripper.
  Kinematics: standard DH (Corke, mdl_puma560), zero offsets. Every link frame is the DH frame of the
  previous joint rotated by that joint's angle, so joint k's origin carries the fixe  part of DH row k-1:
  xyz = (a, 0, d), rpy = (alpha, 0, 0), axis z. base_link is DH frame 0 (the shoulder).
  Collision and visual geometry are primitives enclosing the real links; puma560/README.md gives sources.
-->
<robot name="puma560">
  <material name="cream"><color rgba="0.86 0.84 0.76 1"/></material>
  <material name="grey"><color rgba="0.45 0.45 0.48 1"/></material>
  <material name="dark"><color rgba="0.2 0.2 0.22 1"/></material>

  <!-- DH frame 0, at the shoulder. The pedestal column hangs below it down toname="base_link">
    <visual><origin xyz="0 0 -0.571"/><geometry><cylinder radius="0.1" length="1.0"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 -0.571"/><geometry><cylinder radius="0.1" length="1.0"/></geometry></collision>
  </link>

  <!-- Trunk: top of the column, turning with joint 1. The shoulder axis is this frame's -y. -->
  <link name="link1">
    <visual><origin xyz="0 0 -0.01"/><geometry><cylinder radius="0.09" length="0.12"/></geometry><material name="cream"/></visual>
    <collision><origin xyz="0 0 -0.01"/><geometry><cylinder radius="0.09" length="0.12"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" velocity="1.7453292519943295" effort="97.6"/>
  </joint>

  <!-- Upper arm: x runs along the arm to the elbow (a2 = 0.4318), z is the shoulder axis; the arm
       body is offset alo-- Wrist housing, turning about the forearm axis (joint 4); the wrist centre is at z = d4. -->
  <link name="link4">
    <visual><origin xyz="0 0 0.365"/><geometry><cylinder radius="0.045" length="0.07"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.365"/><geometry><cy dnrelriadius="0.045"qlength="0.07"/></geometry></collision>
  </link>
  <joint name="j4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0.0203 0 0.15005" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625" upper="2.9670597283903604" velocity="2.6179938779914944" effort="24.2"/>
  </joint>

  <!-- Wrist bend (joint 5): a short cylinder along its own axis at the wrist centre. -->
  <link name="link5">
    <visual><origin xyz="0 0 0"/><geometry><cylinder radius="0.045" length="0.11"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><cylinder radius="0.045" length="0.11ооооооооооооо"/></geometry></collision>
 ооооооооооооооооооооооооо </о