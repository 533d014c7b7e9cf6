<!-- Creep mode (thesis 1.2): transmission in neutral (the ECU requires it: a selected gear keeps
     it in standby), lever forward, front-only hydrostatic drive, speed proportional to the
     throttle (ecu.creep_max_speed_kmh at 100 %). -->
<scenario name="creep" duration="20" timestep="0.002" output_dt="0.01">
  <terrain type="flat" surface="dry_clay_loam"/>
  <hydraulics config="single_pump_divider"/>
  <schedule>
    <at t="0"  gear="0" throttle="0" mode="creep" direction="1"/>
    <at t="2"  throttle="50"/>
    <at t="10" throttle="100"/>
    <at t="15" throttle="0"/>
  </schedule>
</scenario>
