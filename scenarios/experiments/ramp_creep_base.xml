<!-- Steady climb in creep mode (gradeability_climb_creep.xml): as ramp_base.xml, front-only
     hydrostatic drive at full throttle (ecu.creep_max_speed_kmh, 6 km/h), transmission in neutral. -->
<scenario name="ramp_creep_base" duration="35" timestep="0.002" output_dt="0.05">
  <terrain type="ramp" grade_percent="10" flat_m="10" slope_m="15" top_m="20" surface="dry_clay_loam"/>
  <hydraulics config="single_pump_divider"/>
  <schedule>
    <at t="0" gear="0" throttle="100" mode="creep" direction="1"/>
  </schedule>
</scenario>
