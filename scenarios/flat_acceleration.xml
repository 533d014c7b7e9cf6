<!-- Full-throttle acceleration from rest on flat dry clay loam, upshifting F1 -> F4. -->
<scenario name="flat_acceleration" duration="30" timestep="0.002" output_dt="0.01">
  <terrain type="flat" surface="dry_clay_loam"/>
  <hydraulics config="none"/>
  <schedule>
    <at t="0" gear="1" throttle="0"/>
    <at t="0.5" throttle="100"/>
    <at t="6" gear="2"/>
    <at t="12" gear="3"/>
    <at t="18" gear="4"/>
  </schedule>
</scenario>
