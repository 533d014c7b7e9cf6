<!-- single_pump_divider vs dual_pump_pto (and none) on thesis simulation 3 (scenarios/sim3.xml). -->
<sweep name="configs_sim3" base="../sim3.xml" timeseries="1">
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
