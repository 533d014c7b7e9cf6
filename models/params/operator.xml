<?xml version="1.0"?>
<!-- The operator's hill start with brake and inching pedal (src/operator/hill_start.h). -->
<params>
  <param name="hill_start.inching_rate_pct_per_s" value="20" min="0.1" max="1000"
         source="[est] the inching pedal comes up over 5 s, a deliberate start under load"/>
  <param name="hill_start.brake_release_time_s" value="0.5" min="0.01" max="10"
         source="[est] foot off the brake pedal in half a second once the drive holds"/>
  <param name="hill_start.spin_slip" value="0.12" min="0.01" max="1"
         source="[est] the operator feels wheel spin past about 12 % slip, below the soils' traction peak (15 %, surfaces.xml)"/>
</params>
