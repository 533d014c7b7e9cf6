<?xml version="1.0"?>
<!-- Defaults for `grader-sim size` where a SPEC leaves a value out (same format as models/params,
     but NOT loaded as simulation parameters). The efficiencies here are fallbacks: where
     models/params declares pump.volumetric_efficiency, pump.hydromechanical_efficiency,
     motor.volumetric_efficiency, motor.hydromechanical_efficiency or hub.efficiency, the sizing uses
     the simulator's value, so a sized design and its simulation start from the same figures. -->
<params>
  <param name="sizing.pump_volumetric_efficiency" value="0.96" min="0.5" max="1" source="docs/design.md 6: volumetric 0.96 (MathWorks 0.97; Rexroth)"/>
  <param name="sizing.pump_hydromechanical_efficiency" value="0.92" min="0.5" max="1" source="docs/design.md 6: hydromechanical 0.92 (MathWorks 0.88; Rexroth)"/>
  <param name="sizing.motor_volumetric_efficiency" value="0.96" min="0.5" max="1" source="docs/design.md 6: volumetric 0.96"/>
  <param name="sizing.motor_hydromechanical_efficiency" value="0.92" min="0.5" max="1" source="docs/design.md 6: hydromechanical 0.92"/>
  <param name="sizing.hub_efficiency" value="0.97" min="0.5" max="1" source="[est] two-stage planetary hub 0.95-0.98 (1-1.5 % per stage)"/>
  <param name="sizing.pto_ratio" value="1" min="0.1" max="10" source="thesis 2.1: single pump driven straight off the engine by a cardan shaft (no PTO gear)"/>
  <param name="sizing.gravity_mps2" value="9.81" min="9" max="10" source="MuJoCo default gravity, as in the simulated scene (tests/common/harness.h kG)"/>
  <param name="sizing.table_points" value="100" min="4" max="1000" source="points of the traction-speed table/plot between 0 and the maximum speed (presentation; the terminal shows ~14 of them)"/>
</params>
