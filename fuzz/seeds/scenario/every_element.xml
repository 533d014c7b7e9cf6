<scenario name="every_element" duration="5" timestep="0.002" output_dt="0.02">
  <terrain type="ramp" grade_percent="12" flat_m="5" slope_m="10" top_m="5" surface="dry_clay_loam" surface_right="ice"/>
  <obstacle x_m="3" y_m="0.8" length_m="0.3" width_m="0.5" height_m="0.1"/>
  <initial heading_deg="15"/>
  <hydraulics config="dual_pump_pto" control="ecu"/>
  <param name="vehicle.mass_kg" value="17000"/>
  <schedule>
    <at t="0" throttle="30" gear="2" awd="1" mode="work" steer_deg="5" blade_force_N="1000"/>
    <at t="1" brake="20" inching="10" diff_lock="1" divider_pos="2" direction="-1"/>
    <at t="2" mode="creep" gear="0" pump_cmd_pct="20" motor_cmd_pct="50" front_load_Nm="10"/>
  </schedule>
</scenario>
