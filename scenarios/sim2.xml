<!-- Thesis Simulation 2 (Table 4.2): upshift F3 -> F4 at 10 s, AWD button at 5 s, throttle rising. -->
<scenario name="sim2" duration="25" timestep="0.002" output_dt="0.01">
  <terrain type="flat" surface="dry_clay_loam"/>
  <hydraulics config="single_pump_divider"/>
  <schedule>
    <at t="0"  gear="3" awd="0" throttle="30" mode="work"/>
    <at t="5"  awd="1" throttle="30"/>
    <at t="10" gear="4" throttle="40"/>
    <at t="15" throttle="50"/>
    <at t="17" throttle="60"/>
    <at t="20" throttle="70"/>
  </schedule>
</scenario>
