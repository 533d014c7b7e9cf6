<?xml version="1.0"?>
<!-- Diesel engine, throttle map and governor (thesis ch. 3.1-3.2, eq. 3.1-3.3; docs/design.md 6).
     Speeds at this interface are in rpm as in the thesis; the code works in rad/s internally. -->
<params>
  <!-- eq. 3.1: desired engine speed = idle + slope * throttle% -->
  <param name="throttle.idle_speed_rpm" value="800" min="0" max="3000"
         source="thesis eq. 3.1 / sec. 3.1: idle 800 rpm"/>
  <param name="throttle.speed_per_pct_rpm" value="14" min="0" max="100"
         source="thesis eq. 3.1: 14 rpm per % throttle (800..2200 rpm over 0..100 %)"/>

  <param name="engine.inertia_kgm2" value="1.2" min="0.01" max="100"
         source="[est] engine + flywheel, docs/design.md 6"/>
  <param name="engine.rated_power_W" value="130000" min="1000" max="2000000"
         source="docs/design.md 6: 130 kW at 2200 rpm (net flywheel power; documents the curve below, not used by the model)"/>

  <!-- Indicated (governor) torque limit. The governor torque is the J1939 'indicated' torque and
       eq. 3.3 friction is subtracted from it (thesis Fig 3.5), so this curve = brake spec + eq. 3.3
       friction: brake torque 480 560 640 700 733 720 680 625 564 Nm at 600..2200 rpm, i.e. 130 kW
       net at 2200 rpm (564 Nm) and peak 1.3 x 564 = 733 Nm net at 1400 rpm. Above 2200 rpm the
       high-idle droop cuts fuel to zero by 2350 rpm; below 600 rpm it falls to zero at standstill. -->
  <param name="engine.max_torque_curve_rpm"
         value="0 600 800 1000 1200 1400 1600 1800 2000 2200 2300 2350" min="0" max="5000"
         source="[est] Deere 6068-class 130 kW shape; docs/design.md 6 (rated 2200, peak at 1400 rpm)"/>
  <param name="engine.max_torque_curve_Nm"
         value="0 557 644 731 798 838 831 798 750 696 350 0" min="0" max="10000"
         source="[est] brake torque (peak 733 Nm = 1.3 x rated 564 Nm) + eq. 3.3 friction; droop to 0 by 2350 rpm"/>

  <!-- eq. 3.3: Tf = ((we - ref)/scale + offset) * gain, we in rpm -->
  <param name="engine.friction_ref_speed_rpm" value="800" min="0" max="3000"
         source="thesis eq. 3.3"/>
  <param name="engine.friction_speed_scale_rpm" value="350" min="1" max="10000"
         source="thesis eq. 3.3"/>
  <param name="engine.friction_offset" value="7" min="-100" max="100"
         source="thesis eq. 3.3 (dimensionless)"/>
  <param name="engine.friction_gain_Nm" value="12" min="0" max="1000"
         source="thesis eq. 3.3"/>
  <param name="engine.friction_fade_speed_rpm" value="100" min="1" max="800"
         source="[est] eq. 3.3 faded smoothly to 0 below this speed so a stopped engine does not turn backwards"/>
  <param name="engine.stall_speed_rpm" value="300" min="0" max="800"
         source="[est] below this the diesel stalls: no fuel until reset (typical 300-400 rpm)"/>

  <!-- eq. 3.2: PI governor C(s) = (Kp s + Ki)/s on the speed error in rpm, output torque in Nm.
       Index 0 = neutral, 1..6 = F1..F6; reverse gear Rk uses index k. The thesis identified gears 3
       and 5 with the same C(s), so every gear gets it by default. -->
  <param name="governor.kp_Nm_per_rpm" value="15 15 15 15 15 15 15" min="0" max="1000"
         source="thesis eq. 3.2 (identified in gears 3 and 5, used for all gears)"/>
  <param name="governor.ki_Nm_per_rpm_s" value="8 8 8 8 8 8 8" min="0" max="1000"
         source="thesis eq. 3.2 (identified in gears 3 and 5, used for all gears)"/>
</params>
