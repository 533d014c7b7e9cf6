<?xml version="1.0"?>
<!-- Tyre-ground force model (src/tyre/README.md). 14.00-24 grader tyre, 1.37 m diameter. -->
<params>
  <param name="tyre.rolling_radius_m" value="0.66" min="0.1" max="2"
         source="docs/design.md 6: 14.00-24 tyre, rolling radius 0.66 m [est] from 1.37 m diameter"/>
  <param name="tyre.tread_stiffness_N_per_m" value="2000000" min="1e4" max="1e8"
         source="[est] tread (carcass + tread) stiffness between rim and patch, a tyre property (TMeasy: Rill, First order tire dynamics, 2006; Road Vehicle Dynamics 2011, ch. 3, where c_x is a tyre datum). Chosen so that the small-slip relaxation length sigma = N k0 / c is 0.12 m on dry clay loam at 27 kN and 0.42 m on concrete at 30 kN (Pacejka ch. 7-8: sigma_kappa = C_Fkappa / C_Fx, of the order of the contact length); 2 MN/m equals the old concrete spring, so omega*dt = 0.24 at 2 ms (README 4). Physical max deflection mu_p N / c = 7 mm on clay loam, 13 mm on concrete"/>
  <param name="tyre.initial_slope_ratio" value="2.5" min="2" max="4"
         source="TMeasy (Hirschberg, Rill, Weinfurter 2007) data: dF0*sM/FM = 2.5-3 for road tyres; 2.5 for a soft off-road tyre [est]"/>
  <param name="tyre.low_speed_damping_Ns_per_m" value="15000" min="0" max="1e6"
         source="[est] tread damping d of TMeasy (Rill 2006: F = c x_e + d dx_e/dt); README 4: damping ratio 0.43 of the wheel-spin mode, d*dt/m = 0.21 at 2 ms; also damps the body-on-tread-spring mode of a braked machine"/>
  <param name="tyre.static_slide_speed_mps" value="0.5" min="0.01" max="10"
         source="[est] Stribeck-type speed: below it the falling branch of the patch friction fades out (sliding friction rises from mu_slide to mu_peak), so the patch solve stays unique and a stopping wheel has no stick-slip (README 2, T7)"/>
  <param name="tyre.rolling_resistance_smoothing_mps" value="0.2" min="0.001" max="5"
         source="[est] README 4: keeps c_rr*N*R^2/(v*J)*dt = 0.2 at c_rr 0.1, 30 kN, J 65 kg m2, dt 2 ms"/>
</params>
