<scenario name="profile" duration="5" timestep="0.002" output_dt="0.02">
  <terrain type="profile" surface="dry_clay_loam">
    <point x_m="10" z_m="0"/>
    <point x_m="30" z_m="2" cross_slope_percent="3"/>
    <point x_m="45" z_m="2"/>
    <point x_m="60" z_m="1.1" cross_slope_percent="-2"/>
  </terrain>
  <hydraulics config="single_pump_divider"/>
  <schedule>
    <at t="0" throttle="60" gear="1" awd="1" mode="work" wheel_steer_deg="10" lean_deg="-5"/>
  </schedule>
</scenario>
