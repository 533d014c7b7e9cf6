<!-- Steady climb (gradeability_climb.xml): a rolling start at the set speed, F1 at full throttle
     (about 4.5 km/h on the level): 10 m of level run-up (the machine is at its speed after 2 s),
     then a 15 m slope at grade_percent and a level top. Climbed: the tandem centre reached the
     top within 35 s. RWD with hydraulics none; the sweep switches on AWD. -->
<scenario name="ramp_base" duration="35" timestep="0.002" output_dt="0.05">
  <terrain type="ramp" grade_percent="10" flat_m="10" slope_m="15" top_m="20" surface="dry_clay_loam"/>
  <!-- Sharp toe and crest (3 tyre radii): the closed form holds the grade over the whole 15 m; at
       the default 20 m a 60 % slope would keep its grade over 3 m only and be climbed on momentum. -->
  <param name="terrain.vertical_curve_radius_m" value="2"/>
  <hydraulics config="none"/>
  <schedule>
    <at t="0" gear="1" throttle="100" awd="1" mode="work"/>
  </schedule>
</scenario>
