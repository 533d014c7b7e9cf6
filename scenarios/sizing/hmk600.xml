<!-- Thesis design (HMK 600 MG class, docs/design.md 6): 16 t, 30 % on the front axle, 14.00-24 tyres,
     AWD up to ~27 km/h, one pump off the engine at 2200 rpm (no PTO), 400 bar, hub ratio 30.
     The requirement (20 % grade on dry clay loam, 0.3 m/s2, the front drive asked for all of it)
     exceeds the front adhesion, so the drive is sized to mu x front axle load. With 25 kW of the
     130 kW engine this gives the thesis' A4VG 56 pump and a Vg min of ~17.4 cc (docs/design.md: 18 cc). -->
<sizing name="hmk600">
  <vehicle mass_kg="16000" front_axle_share="0.30" wheel_radius_m="0.66"/>
  <requirements max_speed_kmh="27" grade_percent="20" surface="dry_clay_loam" acceleration_mps2="0.3"/>
  <drive power_regulation_kW="25" pump_speed_rpm="2200" pto_ratio="1" max_dp_bar="400" hub_ratio="30"
         motors="2" traction_share="1"/>
  <efficiencies pump_volumetric="0.96" pump_hydromechanical="0.92" motor_volumetric="0.96"
                motor_hydromechanical="0.92" hub="0.97"/>
</sizing>
