<!-- Gradeability by steady climb from a rolling start (ramp_base.xml, F1 full throttle): every
     surface preset, RWD and AWD, the steepest 15 m slope climbed to the top, bisection to 0.5 %. -->
<sweep name="gradeability_climb" base="ramp_base.xml">
  <vary name="terrain.surface" values="concrete dry_clay_loam wet_clay_loam rutted_clay quarry loose_gravel dry_sand wet_sand packed_snow ice"/>
  <vary name="hydraulics.config" values="none single_pump_divider"/>
  <bisect name="terrain.grade_percent" from="0" to="80" resolution="0.5" pass="climbed"/>
  <output column="rollback_m"/>
  <output column="final_speed_kmh"/>
  <output column="mean_slip_rear"/>
  <output column="mean_slip_front"/>
  <output column="mean_traction_front_N"/>
  <output column="mean_traction_rear_N"/>
  <output column="fuel_l"/>
</sweep>
