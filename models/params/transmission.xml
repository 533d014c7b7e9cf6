<?xml version="1.0"?>
<!-- Powershift transmission, clutch/inching, driveline coupling, differential and service brakes
     (thesis sec. 3.3, eq. 3.4-3.5; docs/design.md 6). -->
<params>
  <!-- eq. 3.4: total ratio i_total = i_tm * i_d * i_t (transmission x differential x tandem) -->
  <param name="transmission.ratio_forward" value="121.6 73.0 47.6 31.3 21.1 13.7" min="1" max="1000"
         source="docs/design.md 6: total ratios F1..F6, fitted to Cat 140M speeds (4.5..40 km/h at 2200 rpm)"/>
  <param name="transmission.ratio_reverse" value="121.6 47.6 21.1" min="1" max="1000"
         source="docs/design.md 6: R1..R3 = F1, F3, F5 (magnitudes; reverse sign applied in code)"/>
  <param name="transmission.shift_time_s" value="0.4" min="0" max="5"
         source="[est] powershift 0.3-0.5 s; thesis models the shift as an open gear on a timer"/>

  <!-- eq. 3.5, applied in the direction of power flow -->
  <param name="driveline.efficiency" value="0.88" min="0.1" max="1"
         source="[est] docs/design.md 6: transmission + differential + tandem 0.85-0.90"/>
  <param name="driveline.efficiency_blend_power_W" value="500" min="1" max="100000"
         source="[est] power band over which eta switches between driving and overrun (avoids chatter at standstill)"/>

  <!-- Engine-to-wheel coupling, defined on the output (sprocket) side so it does not scale with
       ratio^2. With ~280 kg m^2 of rear wheel inertia (2 x (65 + 75)) the mode is
       sqrt(1.5e6/280) = 73 rad/s (11.7 Hz): w*dt = 0.15 and C*dt/J = 0.29 at dt = 2 ms, so the
       wheels, stepped explicitly by MuJoCo, stay stable in every gear. -->
  <param name="driveline.stiffness_out_Nm_per_rad" value="1.5e6" min="1" max="1e9"
         source="[est] driveline mode ~10 Hz with ~300 kg m^2 wheel inertia; explicit-stable at 2 ms"/>
  <param name="driveline.damping_out_Nms_per_rad" value="4e4" min="0" max="1e8"
         source="[est] C*dt/J = 0.29 at 2 ms with ~280 kg m^2; damping ratio ~1 on the wheel mode"/>

  <!-- Clutch between engine and transmission input (engine side). Inching opens it linearly. -->
  <param name="clutch.capacity_Nm" value="1800" min="0" max="100000"
         source="[est] ~2.5 x peak net engine torque (733 Nm)"/>
  <param name="clutch.engage_time_s" value="0.8" min="0" max="10"
         source="[est] powershift clutch modulation 0.5-1.5 s (ZF WG-series fill and ramp)"/>
  <param name="clutch.antistall_low_rpm" value="500" min="0" max="2000"
         source="[est] anti-stall: clutch capacity gone at this engine speed (transmission ECU underspeed protection)"/>
  <param name="clutch.antistall_high_rpm" value="700" min="1" max="2500"
         source="[est] anti-stall: full clutch capacity above this engine speed (just under 800 rpm idle)"/>

  <!-- Differential lock: friction element between the left and right sprockets. Antisymmetric
       inertia 140*140/280 = 70 kg m^2: w*dt = sqrt(5e5/70)*0.002 = 0.17, C*dt/J = 0.29. -->
  <param name="differential.lock_capacity_Nm" value="1e5" min="0" max="1e8"
         source="[est] above the full F1 output torque (~80 kNm): the lock does not slip"/>
  <param name="differential.lock_stiffness_Nm_per_rad" value="5e5" min="1" max="1e9"
         source="[est] explicit-stable at 2 ms on 70 kg m^2 (w*dt = 0.17)"/>
  <param name="differential.lock_damping_Nms_per_rad" value="1e4" min="0" max="1e8"
         source="[est] C*dt/J = 0.29 at 2 ms on 70 kg m^2; damping ratio 0.85"/>

  <!-- Service brakes, one friction element per braked (rear) wheel, wheel to frame. -->
  <param name="brake.max_torque_per_wheel_Nm" value="15000" min="0" max="1e6"
         source="[est] 2 x the 7.4 kNm/wheel that holds 16 t on a 30 % grade with 4 braked wheels (r 0.66 m)"/>
  <param name="brake.stiffness_Nm_per_rad" value="1e6" min="1" max="1e9"
         source="[est] explicit-stable at 2 ms on the 65 kg m^2 wheel alone: w*dt = sqrt(1e6/65)*0.002 = 0.25"/>
  <param name="brake.damping_Nms_per_rad" value="1e4" min="0" max="1e8"
         source="[est] C*dt/J = 0.31 on 65 kg m^2 at 2 ms; damping ratio 0.62 (65) / 0.42 (140 kg m^2)"/>
</params>
