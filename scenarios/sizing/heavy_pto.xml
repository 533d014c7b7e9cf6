<!-- A heavier 20 t grader with the thesis' dual-pump configuration (thesis 2.1: two pumps on a PTO
     at 1.2 x engine speed, one closed loop per wheel motor; the simulator's dual_pump_pto), a given
     front traction of 30 kN, 35 km/h top AWD speed, and 420 bar (above the 400 bar nominal: the
     report warns that this is peak duty only). -->
<sizing name="heavy_pto">
  <vehicle mass_kg="20000" front_axle_share="0.30" wheel_radius_m="0.72"/>
  <requirements max_speed_kmh="35" traction_N="30000" mu="0.55"/>
  <drive power_regulation_kW="45" pump_speed_rpm="2520" pto_ratio="1.2" max_dp_bar="420" hub_ratio="32" motors="2" pumps="2"/>
</sizing>
