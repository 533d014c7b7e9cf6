<!-- Braked hold on a 20 % grade at mu 0.6, engine idling in neutral: the machine must not creep. -->
<scenario name="slope_hold" duration="20" timestep="0.002" output_dt="0.01">
  <terrain type="slope" grade_percent="20" friction="0.6" rolling_resistance="0.02"/>
  <hydraulics config="none"/>
  <schedule>
    <at t="0" gear="0" throttle="0" brake="100"/>
  </schedule>
</scenario>
