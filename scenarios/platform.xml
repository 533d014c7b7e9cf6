<!-- Platform rig (thesis 4.1.6): frame on stands, wheels free; F3, throttle steps. -->
<scenario name="platform" duration="15" timestep="0.002" output_dt="0.01">
  <terrain type="platform"/>
  <hydraulics config="none"/>
  <schedule>
    <at t="0" gear="3" throttle="0"/>
    <at t="2" throttle="0"/>
    <at t="2" throttle="50"/>
    <at t="8" throttle="50"/>
    <at t="8" throttle="100"/>
  </schedule>
</scenario>
