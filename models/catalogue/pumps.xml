<?xml version="1.0"?>
<!-- Closed-circuit variable pumps for `grader-sim size` (src/sizing/README.md).
     size_cc: geometric displacement Vg max [cm3/rev]; max_speed_rpm: maximum speed at Vg max;
     nominal_pressure_bar / max_pressure_bar: nominal and peak differential pressure.
     [est] marks a figure recalled from the data sheet, not re-checked against the current edition. -->
<pumps>
  <series name="Rexroth A4VG series 32" source="Bosch Rexroth RE 92003 (A4VG series 32): sizes 28-125, nominal 400 bar, maximum 450 bar, closed circuit">
    <unit size_cc="28"  max_speed_rpm="4250" nominal_pressure_bar="400" max_pressure_bar="450" source="RE 92003 technical data; speed [est]"/>
    <unit size_cc="40"  max_speed_rpm="4000" nominal_pressure_bar="400" max_pressure_bar="450" source="RE 92003 technical data; speed [est]"/>
    <unit size_cc="56"  max_speed_rpm="3600" nominal_pressure_bar="400" max_pressure_bar="450" source="RE 92003 technical data (docs/design.md 6: 56 cc, 3600 rpm)"/>
    <unit size_cc="71"  max_speed_rpm="3300" nominal_pressure_bar="400" max_pressure_bar="450" source="RE 92003 technical data; speed [est]"/>
    <unit size_cc="90"  max_speed_rpm="3050" nominal_pressure_bar="400" max_pressure_bar="450" source="RE 92003 technical data; speed [est]"/>
    <unit size_cc="125" max_speed_rpm="2850" nominal_pressure_bar="400" max_pressure_bar="450" source="RE 92003 technical data; speed [est]"/>
  </series>
</pumps>
