<!-- Steady drawbar pull vs slip in creep mode (front-only drive), as drawbar_loadcar.xml. -->
<sweep name="drawbar_loadcar_creep" base="loadcar_creep_base.xml">
  <vary name="terrain.surface" values="dry_clay_loam wet_sand"/>
  <vary name="schedule.load_speed_kmh" values="0.25 0.5 0.75 1 1.5 2 2.5 3 4 5 5.5"/>
  <output column="steady_draft_N"/>
  <output column="steady_speed_kmh"/>
  <output column="steady_slip_rear"/>
  <output column="steady_slip_front"/>
  <output column="fuel_rate_mean_lph"/>
  <output column="drawbar_work_kJ"/>
  <output column="fuel_per_drawbar_work_l_per_kNkm"/>
  <output column="heat_kJ"/>
</sweep>
