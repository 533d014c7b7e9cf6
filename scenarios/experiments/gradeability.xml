<!-- Gradeability: for every surface preset and drive mode, climb from rest at full throttle in F1
     (20 s, the machine counts as climbing when it made > 1 m net uphill and still moves up).
     RWD = hydraulics none (front axle dead); AWD = single_pump_divider with awd 1 (base).
     Steepest grade climbed per (surface, mode) = the largest grade with climbed = 1 (2 % grid;
     refine with a second sweep around it); final_speed_kmh on a climbed grade is the steady
     climbing speed.
       grader-sim sweep scenarios/experiments/gradeability.xml -j 2 -o out/gradeability
       python3 scenarios/experiments/report.py out     (tables + plots)
     10 surfaces x 2 modes x 31 grades = 620 runs of 20 s. -->
<sweep name="gradeability" base="slope_base.xml">
  <vary name="terrain.surface" values="concrete dry_clay_loam wet_clay_loam rutted_clay quarry loose_gravel dry_sand wet_sand packed_snow ice"/>
  <vary name="hydraulics.config" values="none single_pump_divider"/>
  <vary name="terrain.grade_percent" from="0" to="60" step="2"/>
  <output column="climbed"/>
  <output column="displacement_x_m"/>
  <output column="final_speed_kmh"/>
  <output column="max_speed_kmh"/>
  <output column="mean_slip_rear"/>
  <output column="mean_slip_front"/>
  <output column="mean_traction_front_N"/>
  <output column="mean_traction_rear_N"/>
</sweep>
