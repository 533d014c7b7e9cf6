<?xml version="1.0"?>
<!-- AWD controller (ECU) calibration: plugins/hydrostatic/ecu (thesis 4.1.3-4.1.4, 4.2, Fig 4.27;
     creep mode thesis 1.2). The first block is the controller's own copy of the plant data, as on
     a real ECU. A copy declared from="plant.name" follows that plant parameter (one source: a
     sized design, `grader-sim size -o`, sets the plant and the ECU is calibrated to it) until the
     ecu.* parameter itself is overridden, so a calibration error is still simulated by
     overriding only one side. Each source names the value it reproduces. -->
<params>
  <!-- Plant knowledge (eq. 4.3-4.19) -->
  <param name="ecu.pump_max_displacement_cc" from="pump.max_displacement_cc" value="56" min="1" max="1000"
         source="= pump.max_displacement_cc; docs/design.md 6: A4VG 56 class, 56 cc/rev"/>
  <param name="ecu.pump_volumetric_efficiency" from="pump.volumetric_efficiency" value="0.96" min="0.5" max="1"
         source="eq. 4.4 eta_p; = pump.volumetric_efficiency, docs/design.md 6 (0.96)"/>
  <param name="ecu.motor_max_displacement_cc" from="motor.max_displacement_cc" value="75" min="1" max="1000"
         source="= motor.max_displacement_cc; thesis sec. 2.6.3: 75 cc/rev"/>
  <param name="ecu.motor_min_displacement_cc" from="motor.min_displacement_cc" value="18" min="1" max="1000"
         source="= motor.min_displacement_cc; docs/design.md 6: 18 cc/rev [est] so the AWD reaches ~27 km/h"/>
  <param name="ecu.motor_volumetric_efficiency" from="motor.volumetric_efficiency" value="0.96" min="0.5" max="1"
         source="eq. 4.5-4.10 eta_M; = motor.volumetric_efficiency, docs/design.md 6 (0.96)"/>
  <param name="ecu.pump_leakage_lpm_per_bar" value="0.0123" min="0" max="10"
         source="eq. 2.11: the pump's leakage is linear in dp, (1 - 0.96) x 56 cc x 2200 rpm = 4.93 L/min at its nominal 400 bar (pump.* in hydraulics.xml)"/>
  <param name="ecu.motor_leakage_lpm_per_bar" value="0.0117" min="0" max="10"
         source="eq. 2.11 for each motor: (1/0.96 - 1) x 75 cc x 1500 rpm = 4.69 L/min at 400 bar (motor.* in hydraulics.xml)"/>
  <param name="ecu.front_torque_efficiency" value="0.88" min="0.5" max="1"
         source="motor hydromechanical 0.92 x hub 0.96 (docs/design.md 6, hub.efficiency): wheel torque per ideal V dp"/>
  <param name="ecu.front_friction_torque_Nm" value="120" min="0" max="100000"
         source="both motors' no-load friction at the wheels: 2 x motor.friction_noload_Nm (2 Nm) x hub.ratio (30); subtracted from the pressure's torque while the motors turn"/>
  <param name="ecu.divider_loss_a_bar" from="divider.loss_a_bar" value="0" min="0" max="50"
         source="eq. 4.12 a; = divider.loss_a_bar (the ECU's copy of the valve curve; zeroed by the binding for dual_pump_pto)"/>
  <param name="ecu.divider_loss_b_bar_per_lpm" from="divider.loss_b_bar_per_lpm" value="0.03" min="0" max="10"
         source="eq. 4.12 b; = divider.loss_b_bar_per_lpm"/>
  <param name="ecu.divider_loss_c_bar_per_lpm2" from="divider.loss_c_bar_per_lpm2" value="6e-4" min="0" max="1"
         source="eq. 4.12 c; = divider.loss_c_bar_per_lpm2"/>
  <param name="ecu.hub_ratio" from="hub.ratio" value="30" min="1" max="200"
         source="N_F of eq. 4.14; = hub.ratio, docs/design.md 6: 30 [est]"/>
  <param name="ecu.rear_ratio_forward" from="transmission.ratio_forward" value="121.6 73.0 47.6 31.3 21.1 13.7" min="1" max="1000"
         source="g of eq. 4.14 for F1..F6; = transmission.ratio_forward, docs/design.md 6"/>
  <param name="ecu.rear_ratio_reverse" from="transmission.ratio_reverse" value="121.6 47.6 21.1" min="1" max="1000"
         source="g for R1..R3 = F1, F3, F5; = transmission.ratio_reverse, docs/design.md 6"/>
  <param name="ecu.driveline_efficiency" from="driveline.efficiency" value="0.88" min="0.1" max="1"
         source="= driveline.efficiency, docs/design.md 6: 0.88 [est]"/>
  <param name="ecu.wheel_radius_m" from="tyre.rolling_radius_m" value="0.66" min="0.1" max="3"
         source="docs/design.md 6: rolling radius 0.66 m (14.00-24)"/>
  <param name="ecu.bulk_modulus_Pa" from="fluid.bulk_modulus_Pa" value="1.0e9" min="1e7" max="3e9"
         source="B of eq. 4.11, 4.26; = fluid.bulk_modulus_Pa, docs/design.md 6: 1 GPa effective"/>
  <param name="ecu.line_volume_m3" from="line.volume_m3" value="1.5e-3" min="1e-6" max="0.1"
         source="V of eq. 3.20 (dp/dt = B/V sum Q); = line.volume_m3, docs/design.md 6: 1.5 L [est]"/>
  <param name="ecu.max_pressure_bar" value="400" min="10" max="1000"
         source="desired-torque and creep pressure cap; docs/design.md 6: A4VG nominal 400 bar (relief 420)"/>
  <param name="ecu.max_hydraulic_power_kW" value="60" min="0.1" max="1000"
         source="[est] P = dp Q / 600 cap: ~46 % of the 130 kW engine so the rear keeps the larger share; pump corner 400 bar x 118 L/min = 79 kW"/>
  <param name="ecu.pump_hydromechanical_efficiency" from="pump.hydromechanical_efficiency" value="0.92" min="0.5" max="1"
         source="= pump.hydromechanical_efficiency, docs/design.md 6 (0.92): the pump's load on the engine, V_p dp / eta, for the net engine torque"/>
  <param name="ecu.pump_drag_torque_Nm" value="8" min="0" max="1000"
         source="each pump's load on the engine at zero stroke: charge pump 11.6 cc/rev x 22 bar (4.1 Nm ideal, RE 92003) plus the pump's no-load drag; 7.9-8.1 Nm measured in this simulation (engine power, AWD off vs configuration none, F1-F3)"/>
  <param name="ecu.engine_reference_torque_Nm" value="838" min="1" max="10000"
         source="J1939 reference engine torque (EC1 SPN 544) for SPN 513: peak of engine.max_torque_curve_Nm (indicated)"/>

  <!-- AWD control law (thesis 4.1.1, 4.1.4, eq. 4.18-4.26, Fig 4.6-4.8) -->
  <!-- Machine, for the load-share estimate and the turn geometry (the ECU's own copy) -->
  <param name="ecu.machine_mass_kg" from="vehicle.mass_kg" value="16000" min="100" max="300000"
         source="= vehicle.mass_kg, docs/design.md 6: 16 000 kg operating mass"/>
  <param name="ecu.cg_height_m" value="1.3" min="0.1" max="10"
         source="docs/design.md 6: CG height 1.3 m [est] (load transfer by grade and acceleration, h / L)"/>
  <param name="ecu.wheelbase_m" value="6.1" min="0.5" max="30"
         source="docs/design.md 6: front axle to tandem centre 6.1 m (Cat 140H 6 086 mm)"/>
  <param name="ecu.draft_height_m" value="0.05" min="0" max="5"
         source="height of the draft's line of action above the ground: the blade's cutting edge, 5 cm (models/grader.xml moldboard); a drawbar hitch would be higher"/>
  <param name="ecu.rolling_resistance" value="0.03" min="0" max="0.5"
         source="[est] rolling resistance the draft estimate subtracts: firm soil 2-3 % (Caterpillar Performance Handbook); an error of 0.05 moves the share by 0.05 x draft_height / wheelbase"/>
  <param name="ecu.articulation_to_rear_axle_m" value="1.0" min="0" max="20"
         source="models/grader.xml: articulation pin 1.0 m ahead of the tandem centre"/>
  <param name="ecu.articulation_to_front_axle_m" value="5.1" min="0.1" max="30"
         source="models/grader.xml: front axle 5.1 m ahead of the articulation pin (wheelbase 6.1 m)"/>
  <param name="ecu.front_track_m" value="2.5" min="0.1" max="10"
         source="docs/design.md 6: track 2.5 m (front wheels at y = +-1.25 m in models/grader.xml)"/>

  <!-- AWD control law: allocation (README.md "Allocation"), inner torque loop (thesis 4.1.1, 4.1.4, eq. 4.18-4.26, Fig 4.6-4.8) -->
  <param name="ecu.front_torque_share" from="vehicle.front_axle_share" value="0.30" min="0" max="1"
         source="static front axle load share s0 on level ground at rest (docs/design.md 6: 30 %; Cat 140H 28.7 %): the allocation asks T_r s / (1 - s) of the front"/>
  <param name="ecu.share_min" value="0.10" min="0" max="1"
         source="[est] the estimated share never leaves share_min..share_max (a grade of 60 % gives 0.17 with h/L = 0.21)"/>
  <param name="ecu.share_max" value="0.45" min="0" max="1"
         source="[est] upper bound of the estimated share (downhill, braking)"/>
  <param name="ecu.share_filter_time_s" value="0.3" min="0.001" max="10"
         source="[est] low-pass on the share estimate: the draft and acceleration terms come from derivatives and torques that ring at the tyres' ~3 Hz"/>
  <param name="ecu.front_lead" value="0" min="-0.1" max="0.1"
         source="rolling-radius calibration r_rear / r_front - 1 of the synchronous speed: 0 for equal 14.00-24 tyres front and rear (docs/design.md 6). The thesis' 1.5 % lead (4.1.6) is an outcome of the torque split, not a target (README.md)"/>
  <param name="ecu.slip_band" value="0.04" min="0" max="1"
         source="[est] slip limiter: the front wheels may turn this much faster than the rear reference (x geometry) before their torque is cut (issue bound: front slip <= rear + 3 % plus the tyres' spread)"/>
  <param name="ecu.slip_cut_width" value="0.04" min="0.001" max="1"
         source="[est] slip limiter: the torque falls linearly to 0 over this much more relative slip (a proportional band, no switching)"/>
  <param name="ecu.slip_recovery_time_s" value="0.3" min="0.001" max="10"
         source="[est] slip limiter: a cut acts at once, the torque comes back over this time constant (restored as fast as it cut, it cycled 0-18 kNm in 0.2 s on a full-throttle F1 start)"/>
  <param name="ecu.hydrostatic_retarding" value="0" min="0" max="1"
         source="1 = the front brakes in proportion to a negative net engine torque (deliberate hydrostatic retarding); 0 = never (default: no hydrostatic braking unless asked)"/>
  <param name="ecu.torque_error_gain_per_s" value="15" min="0.1" max="1000"
         source="[est] Fig 4.8 error coefficient k: on the machine the tyres' slip compliance slows the torque loop well below k (k = 5 took ~0.7 s to settle after activation in simulation 1; 15 settles within 1 s; 1/k = 0.067 s on the ideal plant)"/>
  <param name="ecu.eec1_torque_resolution_pct" value="1" min="0" max="10"
         source="SAE J1939-71 SPN 513 / 514 (EEC1 actual, EEC3 nominal friction torque): 1 %/bit"/>
  <param name="ecu.torque_average_time_s" value="0.3" min="0.001" max="10"
         source="[est] the net engine torque is averaged over this time within two counts of the frames (a count flipping at part load in F1 was a 25 % step of the front target); larger changes pass at once"/>
  <param name="ecu.torque_loop_damping" value="0.7" min="0" max="5"
         source="[est] damping ratio of the torque loop with the swashplate's lag (0.46 without the stroke feedback: 20 % overshoot through zero on a lift-off; 0.7 is the usual choice)"/>
  <param name="ecu.torque_rate_filter_time_s" value="0.02" min="0" max="1"
         source="[est] filter of the torque target's rate fed forward in the torque loop (eq. 4.24 tracking law): short against the 2 Hz engine-governor swing it must follow (-7 deg there), long against the EEC1 torque's 1 % steps (10 control cycles); 0 = no rate feedforward"/>
  <param name="ecu.torque_integral_gain_per_s" value="2" min="0" max="100"
         source="[est] integral of the torque feedback (not in the thesis' law): removes the steady torque error from flow the plant model of eq. 4.20 does not know (leakage at part pressure, tyre slip), where 1 L/min of flow error is ~20 bar; zero 2/s, well below k"/>
  <param name="ecu.torque_integral_limit" value="0.15" min="0" max="1"
         source="[est] the integral corrects at most 15 % of full stroke (anti-windup; leakage and slip flows are a few %)"/>
  <param name="ecu.motor_flow_margin" value="0.95" min="0.1" max="1"
         source="[est] the motor table entry is capped to the displacement whose flow at the present speed fits 95 % of the pump's (a downshift: the machine still runs at the old gear's speed, the pump would saturate and the motors brake)"/>
  <param name="ecu.motor_cmd_forward" value="1.0 0.70 0.35 0.12 0.0 0.0" min="0" max="1"
         source="[est] thesis 4.1.4 motor-gear table, F1..F6: largest displacement whose flow at the gear's top speed (2200 rpm) fits 95 % of the pump's"/>
  <param name="ecu.motor_cmd_reverse" value="1.0 0.35 0.0" min="0" max="1"
         source="[est] R1..R3 = the F1, F3, F5 entries (same ratios)"/>
  <param name="ecu.motor_displacement_rate_cc_per_s" from="motor.displacement_rate_cc_per_s" value="80" min="0.1" max="10000"
         source="= motor.displacement_rate_cc_per_s (80 cc/s): the controller's model of the motors' displacement follows its command at this rate"/>
  <param name="ecu.motor_ramp_per_s" value="1.0" min="0.01" max="100"
         source="[est] thesis 4.1.4 activation ramp: min to max motor command in 1 s"/>

  <!-- State machine (thesis 4.2, Fig 4.27; simulation 3) -->
  <param name="ecu.min_engine_speed_rpm" value="500" min="1" max="3000"
         source="[est] engine running (idle 800 rpm, stall 300 rpm)"/>
  <param name="ecu.max_speed_kmh" value="25" min="1" max="100"
         source="[est] AWD cut-out: 18 cc motors with 1.5 % lead use the full pump flow at 2200 rpm at 25.8 km/h"/>
  <param name="ecu.speed_hysteresis_kmh" value="1" min="0" max="20"
         source="[est] re-enable below max_speed_kmh minus this"/>
  <param name="ecu.decel_filter_time_s" value="0.2" min="0.001" max="10"
         source="[est] derivative filter of the CCVS1 speed (1/256 km/h quantisation: 0.005 m/s2 per count)"/>
  <param name="ecu.brake_standstill_kmh" value="0.5" min="0" max="10"
         source="[est] the service brake suspends the AWD only above this speed (Fig 4.27: no front push against braking in motion); at a standstill a hill start takes up the front's torque against the held brakes"/>
  <param name="ecu.decel_on_mps2" value="0.3" min="0" max="10"
         source="[est] deceleration that sets the pump to zero (thesis simulation 3)"/>
  <param name="ecu.decel_off_mps2" value="0.1" min="0" max="10"
         source="[est] deceleration below which the AWD resumes (hysteresis)"/>
  <param name="ecu.decel_max_engine_torque_pct" value="40" min="-125" max="125"
         source="[est] deceleration counts only in overrun (engine below this % torque); a machine slowed by a load stays driven"/>
  <param name="ecu.direction_change_time_s" value="0.1" min="0" max="10"
         source="[est] F/R change: pump commanded to zero and the F/R valve off at least this long (a solenoid valve switches in 50-100 ms); the swashplate's return to zero is measured (ecu.swash_zero_band), not timed (0.5 s of wait left a shuttle at 3.4 km/h in standby)"/>
  <param name="ecu.reversal_speed_kmh" value="1" min="0" max="20"
         source="[est] F/R change: the new direction is taken only below this speed (CCVS1 speed is unsigned)"/>
  <param name="ecu.swash_zero_band" value="0.02" min="0" max="0.5"
         source="[est] swashplate counts as at zero within 2 % of full stroke"/>
  <param name="ecu.shift_timeout_s" value="1.5" min="0" max="10"
         source="[est] an open gear longer than this (powershift 0.4 s) counts as neutral"/>

  <!-- Skid detection -> differential-lock valve position 2 (sec. 2.3.4) -->
  <param name="ecu.skid_on_ratio" value="0.15" min="0" max="2"
         source="[est] |nL - nR| / mean above which a front wheel skids (kept above the inner/outer difference of ordinary steering)"/>
  <param name="ecu.skid_off_ratio" value="0.05" min="0" max="2"
         source="[est] release threshold (hysteresis)"/>
  <param name="ecu.skid_release_time_s" value="1.0" min="0" max="60"
         source="[est] difference below skid_off_ratio this long before the lock opens"/>
  <param name="ecu.skid_speed_floor_rpm" value="100" min="1" max="10000"
         source="[est] motor speed floor of the slip limiter's ratio and of the torque estimate's friction fade, so sensor noise at standstill is neither slip nor friction (the skid test has its own floor, ecu.skid_min_speed_rpm)"/>

  <!-- Engagement and release (README.md: state diagram) -->
  <param name="ecu.sync_gain_per_s" value="5" min="0" max="200"
         source="[est] Sync: integral gain of the motor speed trim (error time constant 0.2 s, once the swashplate has arrived: frozen while it strokes; the feedforward does the rest)"/>
  <param name="ecu.sync_filter_time_s" value="0.1" min="0.001" max="2"
         source="[est] Sync judges the motors' mean speed: unloaded motors ring against the oil's compliance at 3-5 Hz (18 cc, 1 GPa, 1.5 L, 0.008 kg m^2)"/>
  <param name="ecu.pump_time_constant_s" from="pump.displacement_time_constant_s" value="0.08" min="0" max="2"
         source="= pump.displacement_time_constant_s (0.08 s): lead on the pump command while the motors' displacement moves"/>
  <param name="ecu.sync_band_rpm" value="15" min="0" max="1000"
         source="[est] Sync: motor speed within this of wheel x N_F counts as synchronous (15 rpm = 0.5 wheel rpm, 0.12 km/h)"/>
  <param name="ecu.sync_band_ratio" value="0.02" min="0" max="1"
         source="[est] Sync: ...or within this fraction of it (2 % of the flow is ~15 bar/s of pressure rise once the clutches hold, which the torque loop takes out within 0.1 s)"/>
  <param name="ecu.sync_hold_s" value="0.04" min="0" max="5"
         source="[est] Sync: in band this long before the clutches close (20 control cycles)"/>
  <param name="ecu.sync_lead" value="0.015" min="0" max="0.1"
         source="[est] Sync aims this much above the wheels' expected speed (and closes only at or above it): the slip left when the clutches bite then drives the wheels, never brakes them"/>
  <param name="ecu.clutch_fill_time_s" value="0.15" min="0" max="5"
         source="[est] Engage: hub clutch fill to engage pressure, torque target 0 (hub.clutch_time_constant_s 0.1 s: 17 of 22 bar, above the 15 bar engage pressure, after 1.5 time constants)"/>
  <param name="ecu.clutch_release_time_s" value="0.3" min="0" max="5"
         source="[est] Release: clutch valve off, pump kept at the freewheel flow this long before it destrokes (22 bar decays below the 6 bar release pressure in 1.3 time constants of 0.1 s, plus margin)"/>
  <param name="ecu.torque_ramp_time_s" value="0.2" min="0.001" max="10"
         source="[est] Ramp: torque target from 0 to the desired over this time (no jolt; the issue asks 10 % of the desired by 1 s after the button)"/>
  <param name="ecu.release_ramp_time_s" value="0.15" min="0.001" max="10"
         source="[est] Release: torque target to 0 over this time before the clutches open"/>
  <param name="ecu.release_torque_Nm" value="400" min="0" max="100000"
         source="[est] Release: the clutches open once the estimated front torque is below this (1-2 % of the front's traction torque at full load)"/>
  <param name="ecu.release_timeout_s" value="0.6" min="0" max="10"
         source="[est] Release: the clutches open after this long whatever the torque (a stuck pressure must not keep the drive engaged)"/>
  <param name="ecu.decel_debounce_s" value="0.3" min="0" max="10"
         source="[est] deceleration must hold this long before it suspends the AWD (the engagement and a shift last 0.2-0.5 s)"/>

  <!-- Creep mode (thesis 1.2: transmission in neutral, front wheels only) -->
  <param name="ecu.creep_max_speed_kmh" value="6" min="0.1" max="30"
         source="[est] fine grading; 75 cc motors at 6 km/h need 113 L/min (pump 118 L/min at 2200 rpm)"/>
  <param name="ecu.creep_motor_cmd" value="1.0" min="0" max="1"
         source="[est] creep: motors at maximum displacement (maximum torque)"/>
  <param name="ecu.creep_speed_gain" value="0.5" min="0" max="100"
         source="[est] pump stroke per relative front speed error (10 % slow -> +5 % stroke)"/>
  <param name="ecu.pressure_cutoff_band_bar" value="20" min="0.1" max="200"
         source="[est] creep pressure cut-off: the pump destrokes over this band below max_pressure_bar (issue 25: it ended 20 bar above it, at the relief setting of 420 bar)"/>
  <!-- issue 25: turns, creep, traction -->
  <param name="ecu.articulation_rate_filter_time_s" value="0.1" min="0.001" max="5"
         source="[est] derivative filter of the articulation sensor for the skid test's turn-in term (a 25 deg turn-in takes 1-6 s; 0.1 s passes it with a 0.1 s lag)"/>
  <param name="ecu.skid_on_time_s" value="0.4" min="0" max="5"
         source="[est] a skid must last this long before the divider locks: a front wheel climbing a 0.3 m block turns 30-40 % faster than its partner for 0.2-0.35 s (measured, true slip < 0.08), and an unlock's transient relocked it after 8-12 ms; a real skid lasts seconds (the issue asks a lock within 1 s)"/>
  <param name="ecu.skid_min_speed_rpm" value="200" min="1" max="10000"
         source="[est] the skid ratio's speed floor: below 200 motor rpm (6.7 wheel rpm, 1.7 km/h) a difference counts against 200 rpm; two wheels stalled at a wall turn 13 and 32 rpm (a 0.19 'skid' against the old 100 rpm floor); an ice wheel's skid is hundreds of rpm"/>
  <param name="ecu.skid_blank_time_s" value="0.3" min="0" max="5"
         source="[est] no new lock this long after the hub clutches close or the lock opens: the motors snap onto the wheels (3-5 Hz ringing, sync_filter_time_s) and settle within ~0.3 s"/>
  <param name="ecu.creep_accel_mps2" value="0.5" min="0.01" max="10"
         source="[est] creep: the speed reference ramps at this rate (0 to 6 km/h in 3.3 s; a 16 t machine on 0.2-mu snow can do 2 m/s2 with the front's 30 % of the load at most 0.6)"/>
  <param name="ecu.creep_slip_max" value="0.08" min="0" max="1"
         source="[est] creep: the reference stays within 8 % of the ground speed (the rear wheels' CCVS1 speed; they roll free in creep), below the tyres' slip peak of 0.15-0.25 (surfaces.xml)"/>
  <param name="ecu.creep_slip_floor_kmh" value="0.12" min="0" max="10"
         source="[est] creep: ...or within 0.12 km/h of it: from rest the front must turn a little ahead of the ground to break away (a 0.12 km/h surplus is 2.2 L/min with 2 x 75 cc, 240 bar/s in 1.5 L); 0.2 km/h let a step on packed snow slip 0.20 at 0.55 km/h"/>
  <param name="ecu.pressure_cutoff_rate_time_s" value="0.1" min="0" max="2"
         source="[est] creep cut-off acts on the pressure predicted this far ahead: the swashplate's lag (pump.displacement_time_constant_s 0.08 s) plus margin; 0 = the present pressure"/>
  <param name="ecu.lug_speed_rpm" value="1400" min="0" max="5000"
         source="power regulation (thesis 2.1, eq. 2.7): the front's torque gives way before the engine falls below its peak-torque speed (engine.max_torque_curve: peak 838 Nm at 1400 rpm; below it the torque falls with speed and a constant load lugs it down: 549 rpm under the load car on main)"/>
  <param name="ecu.lug_droop_rpm" value="150" min="0" max="2000"
         source="[est] at part pedal the front keeps its full torque down to this far below the governor's set speed (eq. 3.1; the lug speed is then that less lug_band_rpm, if lower than lug_speed_rpm): the governor's own droop under load stays clear of it"/>
  <param name="ecu.lug_band_rpm" value="200" min="1" max="2000"
         source="[est] the front's torque target falls linearly to 0 over this band above the lug speed (a proportional power regulator: 200 rpm is 9 % of rated speed)"/>
  <param name="ecu.engine_idle_speed_rpm" from="throttle.idle_speed_rpm" value="800" min="0" max="3000"
         source="= throttle.idle_speed_rpm, thesis eq. 3.1 (the governor's set speed at zero pedal)"/>
  <param name="ecu.engine_speed_per_pedal_pct_rpm" from="throttle.speed_per_pct_rpm" value="14" min="0" max="100"
         source="= throttle.speed_per_pct_rpm, thesis eq. 3.1 (set speed = idle + 14 rpm per pedal %)"/>
  <!-- issue 25: direction and shifts -->
  <param name="ecu.sync_rollback_limit_rpm" value="300" min="0" max="2000"
         source="[est] creep mode (the front the only drive): Sync closes the clutches, motors at rest and pump at zero, onto front wheels rolling against the drive slower than this (motor side; 10 wheel rpm, 2.5 km/h): the locked motors at minimum displacement then pump at most 2 x 18 cc x 300 rpm = 10.8 L/min into the stopped pump, which its and the motors' leakage (0.0123 + 2 x 0.0117 L/min/bar) settle at 300 bar with no overshoot (first order, V / (B k) = 0.25 s), below ecu.max_pressure_bar (400 bar: 397 rpm); faster, they stay open"/>
  <!-- issue 25: power circulation at take-up ends and shifts -->
  <param name="ecu.engine_inertia_kgm2" from="engine.inertia_kgm2" value="1.2" min="0" max="100"
         source="= engine.inertia_kgm2: the torque the clutch passes on is the engine's net torque less J dw/dt (thesis eq. 3.2's engine balance); in F1 J reflects to 17 700 kg m2 at the wheels, so a 2 Hz swing of +-20 rpm moves the rear's torque +-4 kNm that EEC1 does not show"/>
  <param name="ecu.engine_accel_filter_time_s" value="0.02" min="0.001" max="1"
         source="[est] filter of the engine speed's rate for that term: 14 deg of lag at the 2 Hz driveline swing (the 0.2 s deceleration filter lags it 68 deg), 10 control cycles against EEC1's 0.125 rpm counts"/>
  <param name="ecu.torque_landing_time_s" value="0.02" min="0.001" max="1"
         source="[est] with no hydrostatic braking asked for, the commanded torque rate is never below -T / this (T taken ecu.torque_landing_lead_s ahead): the torque lands on zero instead of swinging through it; 0.02 s, under a third of the loop's 1/k (0.067 s), so it binds only on fast drops and a lift-off still falls below 0.3 kNm within 0.1 s (AwdAcceptance.LiftOffAndResumeWithoutBraking: 0.30 kNm at 0.03 s)"/>
  <param name="ecu.torque_landing_lead_s" value="0.04" min="0" max="1"
         source="[est] the landing acts on the torque this far ahead along its rate (filtered over ecu.torque_rate_filter_time_s): the swashplate goes on after the command stops, so on the present torque the floor itself made the loop swing through zero (tests/unit/test_ecu_plant.cpp, Landing: 7.6 % of the drop at 0, 2.5 % at 0.02 s, none from 0.03 s); on the present torque a 10 kNm drop on the machine landed at -0.7 kNm (loaded upshift, dual pump)"/>
  <param name="ecu.pump_lead_filter_time_s" value="0.03" min="0.001" max="1"
         source="[est] filter of the ground speed's and the engine speed's rates for the pump's lead: 0.03 s, well under the swashplate's 0.08 s it makes up (CCVS1's 1/256 km/h counts give 0.04 m/s2 of rate noise at it)"/>
  <param name="ecu.rear_torque_lead_s" value="0.15" min="0" max="1"
         source="[est] a falling rear torque is allocated this far ahead: the front's response, the swashplate's 0.08 s (pump.displacement_time_constant_s) plus the torque loop's 1/k = 0.067 s"/>
  <param name="ecu.rear_torque_rate_filter_time_s" value="0.03" min="0.001" max="1"
         source="[est] filter of the rear torque's rate for that lead: 3 control cycles spread EEC1's 1 % steps, 21 deg of lag at the 2 Hz driveline swing"/>
  <param name="ecu.takeup_slip_band_rpm" value="15" min="0" max="1000"
         source="[est] the transmission clutch counts as locked (no take-up to predict) below this slip, engine side: EEC1's 0.125 rpm counts and CCVS1's 1/256 km/h (x g / r, about 2 rpm in F1) well inside it; the value ecu.sync_band_rpm has, which it used before it had its own"/>
  <!-- The machine side of the link (plugins/hydrostatic/binding/ecu_link.h), not the ECU's calibration. -->
  <param name="ecu_link.ccvs1_wheel_radius_m" from="tyre.rolling_radius_m" value="0.66" min="0.1" max="3"
         source="the transmission ECU's tyre radius for the CCVS1 wheel-based speed (SPN 84) from its output shaft: = tyre.rolling_radius_m, docs/design.md 6 (0.66 m)"/>
  <param name="ecu_link.brake_switch_pct" value="5" min="0" max="100"
         source="[est] service brake switch (CCVS1 SPN 597) closes above this pedal travel: pedal free play, so a resting foot does not cut the AWD"/>
  <param name="ecu_link.steer_sensor_resolution_deg" value="0.5" min="0" max="5"
         source="[est] steer angle sensor step, coarse: below it the knuckle servos' flexing (up to 0.18 deg in a 25 deg articulated turn at F2) reads as no steer; a 0.25 deg error moves a 30 deg turn's ratios by ~1 %. 0 = unquantised"/>
  <param name="ecu_link.cycle_s" value="0.002" min="0.0001" max="0.05"
         source="[est] the controller's task period, whatever the simulation step: its calibration counts in it (ecu.sync_hold_s = 20 cycles, the rate filters 10 cycles)"/>
</params>
