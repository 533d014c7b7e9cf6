<!-- Reverse check (`grader-sim size --check`) of the thesis drive as docs/design.md 6 fixed it: one
     A4VG 56 pump at 2200 rpm, two A6VM 55 wheel motors set to Vg min 18 cc, hub ratio 30, 400 bar,
     25 kW power regulation, on the 16 t grader with 30 % on the front axle (dry clay loam).
     Asks: the front drive's tractive effort (pressure vs adhesion), its gradeability alone, the
     speed at Vg max, at two intermediate settings and at Vg min, the power corner and the range. -->
<sizing name="hmk600_check">
  <vehicle mass_kg="16000" front_axle_share="0.30" wheel_radius_m="0.66"/>
  <requirements max_speed_kmh="27" surface="dry_clay_loam"/>
  <drive power_regulation_kW="25" pump_speed_rpm="2200" max_dp_bar="400" hub_ratio="30" motors="2"/>
  <efficiencies pump_volumetric="0.96" pump_hydromechanical="0.92" motor_volumetric="0.96"
                motor_hydromechanical="0.92" hub="0.97" leakage="laminar"/>
  <components pump_cc="56" motor_cc="55" motor_min_cc="18" motor_settings_cc="40 30"
              pump_max_speed_rpm="3600" motor_max_speed_rpm="4450" motor_max_speed_reduced_rpm="7000"/>
</sizing>
