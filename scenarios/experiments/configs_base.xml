<!-- Base of configs.xml: level dry clay loam, F2, 70 % throttle, AWD on, 30 s, grading: a 30 kN
     draft demand at the blade (so fuel per kN km of drawbar work is defined). -->
<scenario name="configs_base" duration="30" timestep="0.002" output_dt="0.05">
  <terrain type="flat" surface="dry_clay_loam"/>
  <hydraulics config="single_pump_divider"/>
  <schedule>
    <at t="0" gear="2" throttle="70" awd="1" mode="work" blade_force_N="30000"/>
  </schedule>
</scenario>
