<!-- Drawbar test with a load car (drawbar_loadcar.xml): level ground, F1, full throttle; the load
     car on the drawbar regulates its pull so the machine travels at load_speed_kmh (F1's free
     speed is about 4.5 km/h). The last 5 s (loadcar.steady_window_s) give the steady point:
     steady_draft_N at steady_slip_rear/front. -->
<scenario name="loadcar_base" duration="15" timestep="0.002" output_dt="0.05">
  <terrain type="flat" surface="dry_clay_loam"/>
  <hydraulics config="none"/>
  <schedule>
    <at t="0" gear="1" throttle="100" awd="1" mode="work" load_speed_kmh="2"/>
  </schedule>
</scenario>
