<?xml version="1.0"?>
<!-- Fuel map of the 130 kW diesel (src/powertrain/fuel_map.h). Brake specific fuel consumption
     (BSFC) over engine speed x brake torque (the governor's indicated torque minus eq. 3.3
     friction), a typical map for a 6-7 l Tier 3 / Stage IIIA off-road diesel, marked [est]: no
     particular engine's data. Built from a Willans line, fuel = a(n) + b(n) P_brake, with
     a(n) = eq. 3.3 friction power x 179 g/kWh (indicated efficiency 0.47 on LHV 42.8 MJ/kg),
     b(n) = 179 g/kWh x (1 + 0.04 ((n - 1500)/700)^2) x (1 + 0.02 (T/T_max)^4) (slightly higher
     at the ends of the speed range and near full load), then tabulated. Its figures sit where
     published Tier 3 maps put them: minimum about 208 g/kWh at 1200-1400 rpm and high load,
     about 232 g/kWh at rated power (2200 rpm, 564 Nm), 260-300 g/kWh at a quarter load, idle
     fuel 1.5 l/h. Cells above the max-torque curve are never reached. -->
<params>
  <param name="fuel.bsfc_speed_rpm" value="800 1000 1200 1400 1600 1800 2000 2200" min="0" max="5000"
         source="[est] speed axis of the map: idle to rated (docs/design.md 6)"/>
  <param name="fuel.bsfc_torque_Nm" value="50 100 200 300 400 500 600 700 800" min="1" max="10000"
         source="[est] brake-torque axis: up to the 733 Nm peak (models/params/engine.xml)"/>
  <!-- one row per speed (800 rpm first), one column per torque -->
  <param name="fuel.bsfc_g_per_kWh"
         value="487 336 261 237 225 219 216 215 213
                508 345 264 237 224 216 213 211 211
                530 355 268 239 224 216 211 209 208
                553 366 273 242 226 217 212 209 208
                578 379 279 246 229 220 214 211 210
                604 392 286 251 234 224 218 215 214
                631 407 295 257 239 229 223 220 218
                659 422 304 265 246 236 230 228 223" min="150" max="2000"
         source="[est] typical 130 kW Tier 3 / Stage IIIA diesel BSFC (Willans-line construction above; min 208, rated 232 g/kWh)"/>
  <param name="fuel.no_load_rate_lph" value="1.51 2.04 2.63 3.29 4.00 4.78 5.62 6.52" min="0" max="100"
         source="[est] zero brake torque, per speed of the axis: eq. 3.3 friction power x 179 g/kWh / 0.835 kg/l"/>
  <param name="fuel.density_kg_per_l" value="0.835" min="0.7" max="1"
         source="EN 590 diesel 0.820-0.845 kg/l at 15 C"/>
  <param name="fuel.lower_heating_value_MJ_per_kg" value="42.8" min="30" max="50"
         source="diesel LHV 42.6-43.0 MJ/kg (EN 590 typical)"/>
</params>
