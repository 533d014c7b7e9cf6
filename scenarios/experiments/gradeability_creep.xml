<!-- Gradeability by hill start in creep mode (slope_creep_base.xml): front-only drive, every
     surface preset, bisection to 0.5 %. -->
<sweep name="gradeability_creep" base="slope_creep_base.xml">
  <vary name="terrain.surface" values="concrete dry_clay_loam wet_clay_loam rutted_clay quarry loose_gravel dry_sand wet_sand packed_snow ice"/>
  <bisect name="terrain.grade_percent" from="0" to="80" resolution="0.5" pass="climbed rollback_m&lt;0.1"/>
  <output column="rollback_m"/>
  <output column="final_speed_kmh"/>
  <output column="mean_slip_rear"/>
  <output column="mean_slip_front"/>
  <output column="mean_traction_front_N"/>
  <output column="mean_traction_rear_N"/>
  <output column="fuel_l"/>
</sweep>
