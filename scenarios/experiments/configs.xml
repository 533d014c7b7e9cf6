<!-- Configuration comparison, part 2 (part 1: configs_sim1..3.xml on the thesis simulations):
     none / single_pump_divider / dual_pump_pto on the level in F2 at 70 % throttle with AWD,
     straight and in a full-lock turn (steer 25 deg), uniform and split-mu (ice on the right).
       grader-sim sweep scenarios/experiments/configs.xml -j 2 -o out/configs -->
<sweep name="configs" base="configs_base.xml" timeseries="1">
  <vary name="terrain.surface_right" values="dry_clay_loam ice"/>
  <vary name="schedule.steer_deg" values="0 25"/>
  <vary name="hydraulics.config" values="none single_pump_divider dual_pump_pto"/>
  <output column="distance_m"/>
  <output column="mean_speed_kmh"/>
  <output column="mean_traction_front_N"/>
  <output column="mean_traction_rear_N"/>
  <output column="mean_traction_total_N"/>
  <output column="sync_error"/>
  <output column="hydraulic_efficiency"/>
  <output column="heat_kJ"/>
  <output column="mean_engine_power_kW"/>
  <output column="max_pressure_bar"/>
  <output column="fuel_l"/>
  <output column="fuel_rate_mean_lph"/>
  <output column="fuel_per_km_l"/>
  <output column="drawbar_work_kJ"/>
  <output column="fuel_per_drawbar_work_l_per_kNkm"/>
</sweep>
