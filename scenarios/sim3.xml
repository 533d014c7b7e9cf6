<!-- Thesis Simulation 3 (Table 4.3): downshift F3 -> F2 at 10 s (the machine slows), throttle 40 % at 20 s. -->
<scenario name="sim3" duration="25" timestep="0.002" output_dt="0.01">
  <terrain type="flat" surface="dry_clay_loam"/>
  <hydraulics config="single_pump_divider"/>
  <schedule>
    <at t="0"  gear="3" awd="0" throttle="30" mode="work"/>
    <at t="5"  awd="1" throttle="30"/>
    <at t="10" gear="2" throttle="30"/>
    <at t="17" throttle="30"/>
    <at t="20" throttle="40"/>
  </schedule>
</scenario>
