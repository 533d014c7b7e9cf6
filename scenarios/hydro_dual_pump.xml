<!-- Platform rig, dual_pump_pto: two pumps on a PTO gear, each in its own closed loop with one
     wheel motor (no divider). Each pump carries one motor, so half the displacement gives the
     single-pump machine's speeds (the sizing tool may write another pump.max_displacement_cc). -->
<scenario name="hydro_dual_pump" duration="16" timestep="0.002" output_dt="0.01">
  <terrain type="platform"/>
  <hydraulics config="dual_pump_pto" control="manual"/>
  <param name="pump.max_displacement_cc" value="28"/>
  <schedule>
    <at t="0" gear="0" throttle="100" awd="1" pump_cmd_pct="0" motor_cmd_pct="100"/>
    <at t="2" pump_cmd_pct="0"/>
    <at t="4" pump_cmd_pct="60"/>
    <at t="8" front_load_Nm="0"/>
    <at t="9" front_load_Nm="2160"/>
    <at t="12" front_load_Nm="2160"/>
    <at t="12" front_load_Nm="0" pump_cmd_pct="-60"/>
  </schedule>
</scenario>
