<!-- Platform rig (thesis 2.6): single pump + divider in manual control. Engine to 2200 rpm, AWD
     clutches on, pump stroked to 50 %, motors at max displacement, then a 75 Nm-per-motor load
     (2250 Nm x eta_hub on each wheel), then full stroke and min motor displacement. -->
<scenario name="hydro_platform_single" duration="20" timestep="0.002" output_dt="0.01">
  <terrain type="platform"/>
  <hydraulics config="single_pump_divider" control="manual"/>
  <schedule>
    <at t="0" gear="0" throttle="100" awd="1" pump_cmd_pct="0" motor_cmd_pct="100"/>
    <at t="2" pump_cmd_pct="0"/>
    <at t="4" pump_cmd_pct="50"/>
    <at t="8" front_load_Nm="0"/>
    <at t="9" front_load_Nm="2160"/>
    <at t="13" front_load_Nm="2160"/>
    <at t="14" front_load_Nm="0" pump_cmd_pct="100" motor_cmd_pct="0"/>
  </schedule>
</scenario>
