<params>
  <!-- Defaults for a surface given by numbers (friction= rolling_resistance=) instead of a preset. -->
  <param name="terrain.custom_slip_peak" value="0.15" min="0.01" max="0.9" source="Wong, Theory of Ground Vehicles: peak traction at 15-25 % slip on soil"/>
  <param name="terrain.custom_slide_ratio" value="0.9" min="0.3" max="1" source="[est] sliding/peak traction ratio on soil, Wong ch. 2"/>
  <param name="terrain.ground_size_m" value="2000" min="50" max="100000" source="[est] half-length of the terrain plane; longer than any run"/>
  <param name="terrain.ramp_half_width_m" value="25" min="3" max="1000" source="[est] ramp width either side of the track; wide enough to turn on"/>
  <param name="terrain.box_piece_m" value="25" min="1" max="1000" source="measured here: cylinder-box contacts fail on 2 km boxes (machine fell through); 25 m pieces hold"/>
</params>
