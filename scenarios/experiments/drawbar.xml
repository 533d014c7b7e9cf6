<!-- Drawbar pull vs slip, transient: the draft demand at the blade ramped 0 -> 250 kN over 40 s
     (drawbar_base.xml), RWD and AWD on two surfaces; per-run timeseries under DIR/runs/<run>/
     (report.py plots them up to the stall). The draft is a reaction (it never exceeds the
     demand and vanishes at standstill), so a stalled machine stays where it stalled.
     pull_moving_N = the highest draft acting while the machine still moved (> 0.3 km/h).
     The steady curve comes from the load car: drawbar_loadcar.xml.
       grader-sim sweep scenarios/experiments/drawbar.xml -j 2 -o out/drawbar -->
<sweep name="drawbar" base="drawbar_base.xml" timeseries="1">
  <vary name="terrain.surface" values="dry_clay_loam wet_sand"/>
  <vary name="hydraulics.config" values="none single_pump_divider dual_pump_pto"/>
  <output column="pull_moving_N"/>
  <output column="max_draft_N"/>
  <output column="max_slip_rear"/>
  <output column="max_slip_front"/>
  <output column="mean_traction_front_N"/>
  <output column="mean_traction_rear_N"/>
  <output column="heat_kJ"/>
</sweep>
