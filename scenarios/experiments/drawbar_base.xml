<!-- Drawbar pull vs slip: on level dry clay loam in F1 at full throttle, a draft demand at the blade
     ramped from 0 to 250 kN over 40 s (blade_force_N schedule channel; the draft acting,
     draft_force_N, is at most that and 0 at standstill) until the machine stalls or spins. timeseries.csv carries blade_force_N, vehicle_speed_kmh and every wheel's slip. -->
<scenario name="drawbar_base" duration="45" timestep="0.002" output_dt="0.05">
  <terrain type="flat" surface="dry_clay_loam"/>
  <hydraulics config="none"/>
  <schedule>
    <at t="0" gear="1" throttle="100" awd="1" mode="work" blade_force_N="0"/>
    <at t="3" blade_force_N="0"/>
    <at t="43" blade_force_N="250000"/>
  </schedule>
</scenario>
