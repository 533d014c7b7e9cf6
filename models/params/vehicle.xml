<params>
  <!-- Whole-machine figures. The MJCF (models/grader.xml) holds the geometry; these two rescale it. -->
  <param name="vehicle.mass_kg" value="16000" min="2000" max="80000" source="HMK 600 MG class 16-20 t; Cat 140H 14 724 kg"/>
  <param name="vehicle.front_axle_share" value="0.30" min="0.1" max="0.6" source="Cat 140H 28.7 %, 130G 30.9 %, DZ-98B 29 %"/>
  <!-- Air resistance, thesis eq. 3.6 -->
  <param name="air.density_kgm3" value="1.2" min="0" max="2" source="ISA sea level, 20 C"/>
  <param name="vehicle.drag_coefficient" value="0.9" min="0" max="3" source="[est] bluff off-highway machine 0.8-1.0"/>
  <param name="vehicle.frontal_area_m2" value="8.5" min="0" max="40" source="[est] 2.5 m wide x 3.4 m tall cab and frame"/>
  <param name="air.wind_speed_mps" value="0" min="-50" max="50" source="thesis eq. 3.6 V_wind; + = in the direction of travel"/>
  <!-- Numerics and start-up -->
  <param name="sim.settle_time_s" value="1.0" min="0" max="10" source="[est] lets the tyres take their static load before t = 0"/>
  <param name="sim.fall_limit_m" value="3" min="0.5" max="1000" source="[est] tandem centre this far below the terrain = fell off or through it (stop, exit 3)"/>
  <param name="sim.max_dof_speed" value="1e4" min="10" max="1e9" source="[est] any joint or body speed above this (m/s or rad/s) is a diverged state, stop with exit 3"/>
  <param name="sim.max_engine_speed_rpm" value="1e5" min="3000" max="1e9" source="[est] engine speed far above any governor (2350 rpm cut-off) = diverged, stop with exit 3"/>
  <param name="platform.ground_drop_m" value="0.4" min="0.05" max="5" source="[est] ground below the wheels on the platform rig"/>
  <param name="rig.front_load_smoothing_radps" value="0.5" min="0.001" max="100" source="[est] smoothing (tanh) of the extra torque a rig test puts on one front wheel (tests/machine/test_hydro_rig.cpp: relief); the dynamometer itself is a stick-slip brake of capacity front_load_Nm"/>
</params>
