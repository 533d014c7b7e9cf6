<!-- The ctest gradeability check's case (tests/physics/test_gradeability.cpp) on a fine grid:
     custom surface mu 0.3, rolling resistance 0.02, RWD and AWD, 14..32 % in 0.5 % steps.
     Closed forms: RWD tan a = (mu a - c (L - a)) / (L - (mu + c) h) = 0.219; AWD mu - c = 0.28. -->
<sweep name="gradeability_mu03" base="slope_base.xml">
  <vary name="terrain.friction" values="0.3"/>
  <vary name="terrain.rolling_resistance" values="0.02"/>
  <vary name="hydraulics.config" values="none single_pump_divider"/>
  <vary name="terrain.grade_percent" from="14" to="32" step="0.5"/>
  <output column="climbed"/>
  <output column="displacement_x_m"/>
  <output column="final_speed_kmh"/>
  <output column="mean_slip_rear"/>
</sweep>
