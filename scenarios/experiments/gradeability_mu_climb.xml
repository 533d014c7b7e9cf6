<!-- Gradeability against the closed forms, both methods' bases on custom surfaces mu 0.3 and 0.6,
     rolling resistance 0.02 (tests/machine/test_gradeability.cpp checks the same):
       RWD tan a = (mu a - c (L - a)) / (L - (mu + c) h)  (L 6.1 m, a 0.7 L, h 1.3 m): 21.9 %, 47.7 %
       AWD tan a ~ mu - c: 28 %, 58 %.
     This file: steady climb; gradeability_mu.xml: hill start. -->
<sweep name="gradeability_mu_climb" base="ramp_base.xml">
  <vary name="terrain.friction" values="0.3 0.6"/>
  <vary name="terrain.rolling_resistance" values="0.02"/>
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
