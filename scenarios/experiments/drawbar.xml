<!-- Drawbar pull vs slip curves for RWD (hydraulics none) and AWD (single_pump_divider,
     dual_pump_pto; awd 1) on two surfaces; per-run timeseries under DIR/runs/<run>/.
       grader-sim sweep scenarios/experiments/drawbar.xml -j 2 -o out/drawbar
     pull_moving_N = the highest blade force at which the machine still moved (> 0.3 km/h). -->
<sweep name="drawbar" base="drawbar_base.xml" timeseries="1">
  <vary name="terrain.surface" values="dry_clay_loam wet_sand"/>
  <vary name="hydraulics.config" values="none single_pump_divider dual_pump_pto"/>
  <output column="pull_moving_N"/>
  <output column="max_slip_rear"/>
  <output column="max_slip_front"/>
  <output column="mean_traction_front_N"/>
  <output column="mean_traction_rear_N"/>
  <output column="heat_kJ"/>
</sweep>
