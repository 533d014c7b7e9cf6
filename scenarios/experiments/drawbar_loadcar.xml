<!-- Steady drawbar pull vs wheel slip of the whole machine (tractor test codes' drawbar test):
     the load car holds each set speed; RWD (none) and AWD (single_pump_divider, dual_pump_pto)
     on two surfaces. Each run is one point of the pull-slip curve.
       grader-sim sweep scenarios/experiments/drawbar_loadcar.xml -j 2 -o out/drawbar_loadcar -->
<sweep name="drawbar_loadcar" base="loadcar_base.xml">
  <vary name="terrain.surface" values="dry_clay_loam wet_sand"/>
  <vary name="hydraulics.config" values="none single_pump_divider dual_pump_pto"/>
  <vary name="schedule.load_speed_kmh" values="0.25 0.5 0.75 1 1.5 2 2.5 3 3.5 4 4.2 4.4"/>
  <output column="steady_draft_N"/>
  <output column="steady_speed_kmh"/>
  <output column="steady_slip_rear"/>
  <output column="steady_slip_front"/>
  <output column="fuel_rate_mean_lph"/>
  <output column="drawbar_work_kJ"/>
  <output column="fuel_per_drawbar_work_l_per_kNkm"/>
  <output column="heat_kJ"/>
</sweep>
