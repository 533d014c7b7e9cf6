<?xml version="1.0"?>
<!-- Draft at the blade/drawbar as a reaction, and the drawbar load car (src/implement/draft.h). -->
<params>
  <param name="blade.draft_reg_speed_mps" value="0.1" min="0.005" max="2"
         source="[est] tanh regularisation speed of the draft (76 % of the demand at 0.36 km/h, 99.5 % at 1.1 km/h); explicit-stable for 500 kN on 16 t at 2 ms"/>
  <!-- Load car PI, tuned on the rigid machine m dv/dt = T - F: kp = 2 zeta w m, ki = w^2 m with
       w = 2 rad/s, zeta = 0.7, m = 16 t. The high kp also keeps the falling branch of the
       traction curve (dT/dv up to ~20 kN/(m/s) at mu 0.5) stable. -->
  <param name="loadcar.kp_N_per_mps" value="4.5e4" min="0" max="1e8"
         source="[est] 2 x 0.7 x 2 rad/s x 16 000 kg"/>
  <param name="loadcar.ki_N_per_m" value="6.4e4" min="0" max="1e8"
         source="[est] (2 rad/s)^2 x 16 000 kg"/>
  <param name="loadcar.max_force_N" value="4e5" min="0" max="5e6"
         source="[est] above any 16-20 t machine's pull (mu 1 x 200 kN)"/>
  <param name="loadcar.steady_window_s" value="5" min="0.1" max="1000"
         source="[est] the sweep's steady_* outputs average the last 5 s of a run (the load car settles in about 3/(zeta w) = 2 s; runs give it that first)"/>
</params>
