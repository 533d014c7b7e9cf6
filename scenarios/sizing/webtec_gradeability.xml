<!-- A published worked example from another machine (Webtec, "Gradeability", hydraulic equations,
     metric form G = 10200 T R / (r GVW) - RR): hydraulic motor torque 117 Nm, overall reduction
     12:1, tyre rolling radius 400 mm, 4500 kg gross vehicle weight on good concrete; answer
     G = 6.5 % grade (the imperial twin, 1000 lbf in, 12:1, 15 in, 10 000 lb: 8.0 - RR = 6.5 %, so
     RR = 1.5 %). One motor drives the whole machine through the reduction (efficiencies 1: the
     example's torque is the output torque). The pump and power are not part of the example. -->
<sizing name="webtec_gradeability">
  <vehicle mass_kg="4500" wheel_radius_m="0.400"/>
  <axle name="drive" load_share="1" motors="1" mu="0.9"/>
  <requirements rolling_resistance="0.015" grade_percent="6.5"/>
  <drive power_regulation_kW="30" pump_speed_rpm="2500" max_dp_bar="250" hub_ratio="12"/>
  <efficiencies pump_volumetric="1" pump_hydromechanical="1" motor_volumetric="1"
                motor_hydromechanical="1" hub="1"/>
  <components pump_cc="28" motor_torque_Nm="117"/>
</sizing>
