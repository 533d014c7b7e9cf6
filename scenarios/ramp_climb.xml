<!-- Rear-drive climb of a 15 % ramp on dry clay loam in F1 at full throttle. -->
<scenario name="ramp_climb" duration="60" timestep="0.002" output_dt="0.02">
  <terrain type="ramp" grade_percent="15" flat_m="15" slope_m="30" top_m="40" surface="dry_clay_loam"/>
  <hydraulics config="none"/>
  <schedule>
    <at t="0" gear="1" throttle="100"/>
  </schedule>
</scenario>
