<!-- A creep-speed front assist (thesis 1: creep mode) for a light 9 t grader: 12 km/h, modest
     traction from eq. 2.6 (8 % grade, loose gravel), small power budget. R <= 3, so Table 2.1 picks
     a variable pump with a fixed-displacement motor. -->
<sizing name="creep_pump_only">
  <vehicle mass_kg="9000" front_axle_share="0.32" wheel_radius_m="0.60"/>
  <requirements max_speed_kmh="12" grade_percent="8" surface="loose_gravel" acceleration_mps2="0.2"/>
  <drive power_regulation_kW="15" pump_speed_rpm="2200" max_dp_bar="350" hub_ratio="25" motors="2"/>
</sizing>
