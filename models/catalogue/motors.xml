<?xml version="1.0"?>
<!-- Variable wheel motors for `grader-sim size` (src/sizing/README.md).
     size_cc: Vg max [cm3/rev]; max_speed_rpm: maximum speed at Vg max; max_speed_reduced_rpm:
     maximum speed at reduced displacement (the limit at Vg min, where the machine reaches its top
     speed); min_displacement_fraction: smallest Vg min / Vg max the series can be set to;
     nominal_pressure_bar / max_pressure_bar: nominal and peak differential pressure.
     [est] marks a figure recalled from the data sheet, not re-checked against the current edition. -->
<motors>
  <series name="Rexroth A6VM series 63" source="Bosch Rexroth RE 91604 (A6VM series 63): sizes 28-200 nominal 400 bar, peak 450 bar; displacement infinitely variable from Vg max to Vg min = 0">
    <unit size_cc="28"  max_speed_rpm="5550" max_speed_reduced_rpm="8750" min_displacement_fraction="0" nominal_pressure_bar="400" max_pressure_bar="450" source="RE 91604 technical data; speeds [est]"/>
    <unit size_cc="55"  max_speed_rpm="4450" max_speed_reduced_rpm="7000" min_displacement_fraction="0" nominal_pressure_bar="400" max_pressure_bar="450" source="RE 91604 technical data; speeds [est]"/>
    <unit size_cc="80"  max_speed_rpm="3900" max_speed_reduced_rpm="6150" min_displacement_fraction="0" nominal_pressure_bar="400" max_pressure_bar="450" source="RE 91604 technical data; speeds [est]"/>
    <unit size_cc="107" max_speed_rpm="3550" max_speed_reduced_rpm="5600" min_displacement_fraction="0" nominal_pressure_bar="400" max_pressure_bar="450" source="RE 91604 technical data; speeds [est]"/>
    <unit size_cc="160" max_speed_rpm="3100" max_speed_reduced_rpm="4900" min_displacement_fraction="0" nominal_pressure_bar="400" max_pressure_bar="450" source="RE 91604 technical data; speeds [est]"/>
  </series>
</motors>
