<?xml version="1.0"?>
<!-- The run monitor's thresholds (src/sim/event_monitor.h, docs/events.md): what counts as an
     event in every run, computed from the simulator's ground truth (true slips, speeds, flows and
     torques), never from the AWD controller's own signals. -->
<params>
  <param name="events.merge_gap_s" value="0.05" min="0" max="10"
         source="[est] a condition that clears for less than this is one event, not several (25 steps at 2 ms; shorter than any operator action)"/>
  <param name="events.axle_fight_kW" value="1.0" min="0" max="1000"
         source="[est] power circulating between the axles (one drives, the other brakes) above 0.8 % of the 130 kW engine: well above the tyre relaxation's ripple (< 0.1 kW in steady work, tests/README.md AwdAcceptance)"/>
  <param name="events.skid_slip_difference" value="0.10" min="0.01" max="1"
         source="[est] a front wheel really skids when its true slip departs from the other's by more than this (true slips are each wheel's own, so a turn's geometry does not count); the tyre peaks at 0.15-0.20 slip (models/params/surfaces.xml), so 0.10 apart is one wheel past its peak"/>
  <param name="events.skid_slip" value="0.30" min="0.05" max="1"
         source="[est] or a front wheel's true slip beyond this, about 1.5-2 x the tyres' peak slip (models/params/surfaces.xml): spinning or sliding"/>
  <param name="events.skid_lookback_s" value="0.3" min="0" max="10"
         source="[est] a divider lock is warranted when a skid was present within this before it: a controller needs a few of its cycles plus the valve's travel"/>
  <param name="events.divider_hold_s" value="2.0" min="0" max="100"
         source="[est] a lock held this long after the last skid is unwarranted from then on: twice the ECU's own release time (ecu.skid_release_time_s 1.0 s)"/>
  <param name="events.clutch_mismatch_rpm" value="150" min="0" max="10000"
         source="[est] hub clutch closing with the motor faster or slower than hub ratio x wheel by more than this (motor side): 2.5 x the ECU's sync band at 25 km/h (2 % of 3000 rpm); above it the clutch closes with a torque snap"/>
  <param name="events.direction_floor_rpm" value="1.0" min="0" max="100"
         source="[est] wheel-side speed below which a direction is not judged (1 rpm = 0.25 km/h on a 0.66 m tyre)"/>
  <param name="events.relief_flow_lpm" value="0.5" min="0" max="1000"
         source="[est] flow over a cross-port relief above this is an event (the relief's own leakage is below 0.1 L/min under 400 bar)"/>
  <param name="events.stall_speed_kmh" value="0.3" min="0" max="10"
         source="[est] machine and front wheels below this: a stall against a load, where the relief (or cut-off) holding the pressure is the design"/>
  <param name="events.cavitation_flow_lpm" value="0.1" min="0" max="1000"
         source="[est] any flow the low side lacks beyond the numerical floor of the circuit's pinned nodes"/>
  <param name="events.cutoff_tolerance_bar" value="10" min="0" max="200"
         source="[est] line pressure above the drive's own pressure limit (ecu.max_pressure_bar) by more than this: the cut-off did not hold it"/>
  <param name="events.engine_lug_speed_rpm" value="1000" min="0" max="3000"
         source="[est] below 1000 rpm the 130 kW curve has fallen to 87 % of its peak and keeps falling (models/params/engine.xml): a diesel pulled below it under load does not recover on its own"/>
  <param name="events.engine_lug_load_fraction" value="0.95" min="0.5" max="1"
         source="[est] under load: the engine gives at least this fraction of its full-load torque at that speed (models/params/engine.xml curve), and its speed falls while it starts"/>
  <param name="events.wheel_lock_slip" value="0.8" min="0.1" max="1"
         source="[est] a wheel's true slip below minus this while the machine moves: braked to near lock (slip -1)"/>
  <param name="events.front_overspin_slip" value="0.30" min="0.05" max="1"
         source="[est] a front wheel's true driving slip above this, 1.5-2 x the tyres' peak slip (models/params/surfaces.xml)"/>
  <param name="events.min_speed_kmh" value="0.5" min="0" max="20"
         source="[est] below this slips are not judged (practical slip is ill-defined near standstill)"/>
  <param name="events.speed_dip_kmh" value="0.3" min="0.01" max="20"
         source="[est] a fall of the travel speed below its recent maximum by more than this, with the throttle held and no brake: about 0.1 m/s, what an operator feels as a jolt"/>
  <param name="events.speed_dip_decay_kmh_per_s" value="0.5" min="0" max="100"
         source="[est] the recent maximum forgets at this rate, so a slow deceleration (a rising load) is not a dip"/>
  <param name="events.tyre_rated_load_N" value="55000" min="1000" max="1e6"
         source="[est] 14.00-24 12PR G-2 grader tyre: ~4250 kg at 40 km/h, ~5600 kg at grading speeds (TRA load tables): the tyre model's calibration range"/>
</params>
