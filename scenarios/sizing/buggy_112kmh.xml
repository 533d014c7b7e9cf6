<!-- Any vehicle, the light and fast end: a 450 kg hydraulic buggy to 112 km/h, two rear wheel
     motors on a 0.30 m wheel through a 3:1 reduction, 30 % grade on asphalt (the rear carries
     60 %, all of eq. 2.6 is the hydrostatic drive's), 300 bar, 20 kW. -->
<sizing name="buggy_112kmh">
  <vehicle mass_kg="450" wheel_radius_m="0.30"/>
  <axle name="front" load_share="0.4"/>
  <axle name="rear" load_share="0.6" motors="2" mu="0.8"/>
  <requirements max_speed_kmh="112" grade_percent="30" rolling_resistance="0.015"/>
  <drive power_regulation_kW="20" pump_speed_rpm="3000" max_dp_bar="300" hub_ratio="3" traction_share="1"/>
</sizing>
