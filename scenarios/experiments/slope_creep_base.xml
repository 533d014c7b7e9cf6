<!-- Hill start in creep mode (gradeability_creep.xml): front-only hydrostatic drive, transmission
     in neutral, lever forward, full throttle (ecu.creep_max_speed_kmh), the operator's hill start
     as in slope_base.xml (its inching pedal has no clutch to work in neutral: the brakes hold
     until the front drive holds the machine). -->
<scenario name="slope_creep_base" duration="20" timestep="0.002" output_dt="0.05">
  <terrain type="slope" grade_percent="10" surface="dry_clay_loam"/>
  <hydraulics config="single_pump_divider"/>
  <schedule>
    <at t="0" gear="0" throttle="100" mode="creep" direction="1" hill_start="1"/>
  </schedule>
</scenario>
