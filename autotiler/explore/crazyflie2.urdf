<?xml version="1.0"?>
<!--
  Crazyflie 2.0 nano-quadrotor with the PULP-Shield, for the closed-loop braking analysis of
  the design-space exploration report (autotiler/explore, docs/explore.md).

  Figures and their sources:
  - Mass of the Crazyflie 2.0: 27 g. Bitcraze product specification; J. Foerster, "System
    Identification of the Crazyflie 2.0 Nano Quadrocopter", BSc thesis, ETH Zurich, 2015.
  - Inertia about the centre of mass, kg m^2 (Foerster 2015, identified):
      Ixx 16.571710e-6, Iyy 16.655602e-6, Izz 29.261652e-6,
      Ixy 0.830806e-6, Ixz 0.718277e-6, Iyz 1.800197e-6.
  - Motor-to-motor diagonal 92 mm, so 46 mm from the centre to each rotor axis, rotors in X
    configuration (Bitcraze specification).
  - PULP-Shield: about 5 g, 30 x 28 mm, mounted on top (Palossi et al., the PULP-DroNet
    paper). Modelled as a point-like box 8 mm above the centre.
  - Rotor thrust limits (the documented extra parameters, carried by the rotor joints):
    limit/@effort = maximum thrust of one rotor in N, limit/@velocity = maximum rotor speed
    in rad/s. Foerster 2015 identified, per rotor, thrust F = 2.130295e-11 c^2
    + 1.032633e-6 c + 5.484560e-4 N and speed w = 0.04076521 c + 380.8359 rad/s for the PWM
    command c in 0..65535; at c = 65535 that is 0.1597 N and 3052 rad/s.
  - <explore_quadrotor> (read by the explore library, ignored by other URDF readers):
      drag_xy: Foerster 2015's linear aerodynamic drag, F = -drag_xy * (sum of rotor speeds)
               * v, drag_xy = 9.1785e-7 kg/rad;
      thrust_map_*: the PWM-to-thrust polynomial above (to get the hover rotor speed);
      speed_map_*: the PWM-to-rotor-speed line above;
      motor_time_constant: first-order lag of a rotor's thrust. NOT from Foerster: an
               assumption (30 ms, the order of magnitude reported for 7 mm coreless motors);
               the report shows its effect;
      attitude_margin: fraction of the maximum thrust kept for attitude control while
               braking (assumption, 0.1);
      max_tilt_deg: a tilt limit of the controller; 90 means none (the thrust limit rules).
-->
<robot name="crazyflie2_pulp_shield">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.027"/>
      <inertia ixx="16.571710e-6" ixy="0.830806e-6" ixz="0.718277e-6"
               iyy="16.655602e-6" iyz="1.800197e-6" izz="29.261652e-6"/>
    </inertial>
  </link>

  <link name="pulp_shield">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <!-- a 30 x 28 x 4 mm plate of 5 g: (m/12)(b^2 + c^2) per axis -->
      <inertia ixx="0.333e-6" ixy="0" ixz="0" iyy="0.381e-6" iyz="0" izz="0.701e-6"/>
    </inertial>
  </link>
  <joint name="shield_mount" type="fixed">
    <parent link="base_link"/>
    <child link="pulp_shield"/>
    <origin xyz="0 0 0.008" rpy="0 0 0"/>
  </joint>

  <!-- Rotors: 46 mm from the centre at 45, 135, 225, 315 degrees (X configuration). -->
  <link name="rotor_1"/>
  <link name="rotor_2"/>
  <link name="rotor_3"/>
  <link name="rotor_4"/>
  <joint name="rotor_1_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_1"/>
    <origin xyz="0.032527 -0.032527 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0.1597" velocity="3052"/>
  </joint>
  <joint name="rotor_2_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_2"/>
    <origin xyz="-0.032527 -0.032527 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0.1597" velocity="3052"/>
  </joint>
  <joint name="rotor_3_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_3"/>
    <origin xyz="-0.032527 0.032527 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0.1597" velocity="3052"/>
  </joint>
  <joint name="rotor_4_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_4"/>
    <origin xyz="0.032527 0.032527 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0.1597" velocity="3052"/>
  </joint>

  <explore_quadrotor drag_xy="9.1785e-7"
                     thrust_map_a2="2.130295e-11" thrust_map_a1="1.032633e-6"
                     thrust_map_a0="5.484560e-4"
                     speed_map_b1="0.04076521" speed_map_b0="380.8359"
                     motor_time_constant="0.030" attitude_margin="0.1" max_tilt_deg="90"/>
</robot>
