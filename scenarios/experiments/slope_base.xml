<!-- Base for the gradeability sweep: from rest, full throttle in F1, uphill on a whole-plane slope,
     the AWD button pressed. With hydraulics none the front axle is dead (RWD); the sweep switches
     hydraulics.config to single_pump_divider for AWD under the ECU. -->
<scenario name="slope_base" duration="20" timestep="0.002" output_dt="0.05">
  <terrain type="slope" grade_percent="10" surface="dry_clay_loam"/>
  <hydraulics config="none"/>
  <schedule>
    <at t="0" gear="1" throttle="100" awd="1" mode="work"/>
  </schedule>
</scenario>
