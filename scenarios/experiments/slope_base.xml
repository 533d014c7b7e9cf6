<!-- Hill start (gradeability.xml): on a whole-plane slope, F1, full throttle, the operator's hill
     start (hill_start="1", src/operator/hill_start.h): brakes on while the inching pedal comes
     up, released once the drive holds the machine, the pedal feathered if the wheels spin.
     Climbed: moving up at the end of the 20 s and rollback_m < 0.1 (the sweep's pass). With
     hydraulics none the front axle is dead (RWD); single_pump_divider + awd 1 is AWD. -->
<scenario name="slope_base" duration="20" timestep="0.002" output_dt="0.05">
  <terrain type="slope" grade_percent="10" surface="dry_clay_loam"/>
  <hydraulics config="none"/>
  <schedule>
    <at t="0" gear="1" throttle="100" awd="1" mode="work" hill_start="1"/>
  </schedule>
</scenario>
