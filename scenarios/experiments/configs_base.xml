<!-- Base of configs.xml: level dry clay loam, F2, 70 % throttle, AWD on, 30 s. -->
<scenario name="configs_base" duration="30" timestep="0.002" output_dt="0.05">
  <terrain type="flat" surface="dry_clay_loam"/>
  <hydraulics config="single_pump_divider"/>
  <schedule>
    <at t="0" gear="2" throttle="70" awd="1" mode="work"/>
  </schedule>
</scenario>
