<params>
  <!-- Defaults for a surface given by numbers (friction= rolling_resistance=) instead of a preset. -->
  <param name="terrain.custom_slip_peak" value="0.15" min="0.01" max="0.9" source="Wong, Theory of Ground Vehicles: peak traction at 15-25 % slip on soil"/>
  <param name="terrain.custom_slide_ratio" value="0.9" min="0.3" max="1" source="[est] sliding/peak traction ratio on soil, Wong ch. 2"/>
  <param name="terrain.ground_size_m" value="2000" min="50" max="100000" source="[est] half-length of the terrain plane; longer than any run"/>
  <param name="terrain.ramp_half_width_m" value="25" min="3" max="1000" source="[est] ramp width either side of the track; wide enough to turn on"/>
  <param name="terrain.vertical_curve_radius_m" value="20" min="2" max="10000" source="[est] rounded toe and crest of a built test ramp: 30x the tyre radius (the tyre follows the surface), a 15 % ramp keeps its grade over 27 of 30 m; roads use 100s of m (AASHTO Green Book ch. 3, vertical curves)"/>
  <param name="terrain.profile_cell_m" value="0.1" min="0.01" max="5" source="[est] height-field sample spacing along x: fold angle between samples cell/radius = 5 mrad at 20 m, under 1 % of the curve's normal-force change"/>
  <param name="terrain.profile_base_m" value="1" min="0.01" max="100" source="[est] drawn thickness of the height field under its lowest point (MuJoCo's base); the contact uses the surface only"/>
  <param name="terrain.profile_margin_m" value="100" min="5" max="10000" source="[est] drawn height field beyond the first and last profile point (the contact holds the end heights beyond it)"/>
</params>
