<!-- Load-car drawbar test in creep mode (drawbar_loadcar_creep.xml): front-only hydrostatic
     drive at full throttle (creep speed up to ecu.creep_max_speed_kmh, 6 km/h), transmission in
     neutral; otherwise as loadcar_base.xml. -->
<scenario name="loadcar_creep_base" duration="15" timestep="0.002" output_dt="0.05">
  <terrain type="flat" surface="dry_clay_loam"/>
  <hydraulics config="single_pump_divider"/>
  <schedule>
    <at t="0" gear="0" throttle="100" mode="creep" direction="1" load_speed_kmh="2"/>
  </schedule>
</scenario>
