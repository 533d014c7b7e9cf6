<!-- Any vehicle: a 12 t all-wheel hydrostatic machine (wheel-loader class), four wheel motors on two
     driven axles, each axle with its own load share and friction, two pumps on a PTO (one closed
     loop per axle side pair), 40 km/h, a 25 degree ramp given in degrees, weight transfer from a
     1.2 m CG height over a 3 m wheelbase, laminar leakage. All of eq. 2.6 is the hydrostatic drive's. -->
<sizing name="awd_four_motors">
  <vehicle mass_kg="12000" wheel_radius_m="0.70" cg_height_m="1.2"/>
  <axle name="front" load_share="0.45" motors="2" mu="0.6" x_m="1.65"/>
  <axle name="rear" load_share="0.55" motors="2" mu="0.6" x_m="-1.35"/>
  <requirements max_speed_kmh="40" grade_deg="15" rolling_resistance="0.03" acceleration_mps2="0.2"/>
  <drive power_regulation_kW="90" pump_speed_rpm="2300" pto_ratio="1.15" max_dp_bar="420" hub_ratio="25" pumps="2"/>
  <efficiencies leakage="laminar"/>
</sizing>
