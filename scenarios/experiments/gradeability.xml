<!-- Gradeability by hill start (slope_base.xml): for every surface preset, RWD (hydraulics none)
     and AWD (single_pump_divider, awd 1), the steepest grade on which the machine starts from rest
     and climbs with under 0.1 m rollback, bracketed by bisection to 0.5 %.
       grader-sim sweep scenarios/experiments/gradeability.xml -j 2 -o out/gradeability
     Other methods: gradeability_climb.xml (steady climb), *_creep.xml (creep mode). -->
<sweep name="gradeability" base="slope_base.xml">
  <vary name="terrain.surface" values="concrete dry_clay_loam wet_clay_loam rutted_clay quarry loose_gravel dry_sand wet_sand packed_snow ice"/>
  <vary name="hydraulics.config" values="none single_pump_divider"/>
  <bisect name="terrain.grade_percent" from="0" to="80" resolution="0.5" pass="climbed rollback_m&lt;0.1"/>
  <output column="rollback_m"/>
  <output column="final_speed_kmh"/>
  <output column="mean_slip_rear"/>
  <output column="mean_slip_front"/>
  <output column="mean_traction_front_N"/>
  <output column="mean_traction_rear_N"/>
  <output column="fuel_l"/>
</sweep>
