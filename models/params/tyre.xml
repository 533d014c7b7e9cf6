<?xml version="1.0"?>
<!-- Tyre-ground force model (src/tyre/README.md). 14.00-24 grader tyre, 1.37 m diameter. -->
<params>
  <param name="tyre.rolling_radius_m" value="0.66" min="0.1" max="2"
         source="DESIGN.md 6: 14.00-24 tyre, rolling radius 0.66 m [est] from 1.37 m diameter"/>
  <param name="tyre.relaxation_length_m" value="0.4" min="0.05" max="2"
         source="[est] Pacejka Tire and Vehicle Dynamics ch.7: sigma of the order of the tyre radius (0.25-0.5 m for 1.37 m tyre); 0.4 keeps omega*dt=0.24 at 2 ms on concrete (README 4)"/>
  <param name="tyre.initial_slope_ratio" value="2.5" min="2" max="4"
         source="TMeasy (Hirschberg, Rill, Weinfurter 2007) data: dF0*sM/FM = 2.5-3 for road tyres; 2.5 for a soft off-road tyre [est]"/>
  <param name="tyre.low_speed_damping_Ns_per_m" value="15000" min="0" max="1e6"
         source="[est] README 4: damping ratio 0.43 of the wheel-spin mode on concrete at 30 kN, c*dt/m = 0.20 at 2 ms"/>
  <param name="tyre.static_slide_speed_mps" value="0.5" min="0.01" max="10"
         source="[est] Stribeck-type speed: below it the sliding limit rises from mu_slide to mu_peak and a wheel at rest stays on the rising branch (README 2, T7)"/>
  <param name="tyre.rolling_resistance_smoothing_mps" value="0.2" min="0.001" max="5"
         source="[est] README 4: keeps c_rr*N*R^2/(v*J)*dt = 0.2 at c_rr 0.1, 30 kN, J 65 kg m2, dt 2 ms"/>
</params>
