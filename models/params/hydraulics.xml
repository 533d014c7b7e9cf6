<?xml version="1.0"?>
<!-- Hydrostatic front drive (plugins/hydrostatic, thesis ch. 2 and sec. 3.5; docs/design.md 6).
     Pressures are gauge (tank = 0 bar). The names the sizing tool writes (pump.*, motor.*, hub.*,
     relief.*, charge.*, fluid.*, line.*) keep their sizing meaning. -->
<params>
  <!-- Fluid and lines, eq. 3.20-3.21 / 4.11 -->
  <param name="fluid.bulk_modulus_Pa" value="1.0e9" min="1e7" max="3e9" source="docs/design.md 6: effective with hoses 0.7-1.2 GPa (oil 1.4-1.8)"/>
  <param name="fluid.density_kgm3" value="870" min="500" max="1200" source="ISO VG 46 mineral oil at 40 C"/>
  <param name="fluid.kinematic_viscosity_m2ps" value="4.6e-5" min="1e-7" max="1e-2" source="ISO VG 46 at 40 C (46 cSt)"/>
  <param name="fluid.cavitation_floor_bar" value="-0.9" min="-1.0" max="0" source="[est] gauge floor ~0.1 bar abs (air release / vapour); no line goes below it"/>
  <param name="line.volume_m3" value="1.5e-3" min="1e-5" max="0.1" source="docs/design.md 6: [est] hose 19-25 mm x 5-6 m per side"/>
  <param name="line.pump_port_fraction" value="0.34" min="0.05" max="0.9" source="[est] single pump: share of the A side at the pump/divider inlet; the rest splits equally between the two motor branches"/>
  <param name="charge.line_volume_m3" value="2e-4" min="1e-4" max="0.01" source="[est] charge gallery, filter and hoses; min: below ~5e-5 the implicit solve fails at the 2 ms step (dual_pump_pto, issue 26)"/>

  <!-- Variable-displacement pump, eq. 2.8, 2.11-2.15, 3.19; Fig 2.6-2.7 -->
  <param name="pump.max_displacement_cc" value="56" min="1" max="1000" source="docs/design.md 6: A4VG 56 class, Rexroth RE 92003"/>
  <param name="pump.max_speed_rpm" value="3600" min="100" max="10000" source="Rexroth RE 92003 (A4VG 56 max speed)"/>
  <param name="pump.pto_ratio" value="1.0" min="0.1" max="5" source="[est] pump speed / engine speed: 1 on the cardan shaft; the PTO gear ratio in dual_pump_pto"/>
  <param name="pump.volumetric_efficiency" value="0.96" min="0.5" max="1" source="docs/design.md 6: MathWorks 0.97, Rexroth; at the nominal point below"/>
  <param name="pump.hydromechanical_efficiency" value="0.92" min="0.5" max="1" source="docs/design.md 6: MathWorks 0.88, Rexroth; at the nominal point below"/>
  <param name="pump.nominal_pressure_bar" value="400" min="10" max="1000" source="docs/design.md 6: A4VG nominal pressure 400 bar (RE 92003)"/>
  <param name="pump.max_pressure_bar" value="450" min="10" max="1000" source="docs/design.md 6: A4VG 56 maximum pressure 450 bar (RE 92003); the run monitor's validity limit of the pump and motor models (out_of_range)"/>
  <param name="pump.nominal_speed_rpm" value="2200" min="100" max="10000" source="thesis 2.6: rated engine speed, where the efficiencies are calibrated (eq. 2.11 w_nom)"/>
  <param name="pump.leakage_external_fraction" value="0.3" min="0" max="1" source="[est] share of pump leakage to the case (rest is A-B cross-port)"/>
  <param name="pump.friction_noload_Nm" value="3" min="0" max="1000" source="[est] eq. 2.15 T0, ~1 % of nominal torque"/>
  <param name="pump.friction_speed_threshold_rpm" value="10" min="0.01" max="1000" source="eq. 2.15 w_thresh, Simscape default order"/>
  <param name="pump.displacement_time_constant_s" value="0.08" min="0.001" max="10" source="[est] LVDT + PID swashplate loop (Fig 2.6) as a first-order lag"/>
  <param name="pump.displacement_rate_per_s" value="2.5" min="0.01" max="100" source="[est] stroking time 0.4 s zero to full (Rexroth EP, typical 0.3-0.6 s)"/>
  <param name="pump.solenoid_start_current_mA" value="200" min="0" max="5000" source="Rexroth EP 24 V: begin of control 200 mA (Fig 2.7 dead band)"/>
  <param name="pump.solenoid_end_current_mA" value="600" min="1" max="5000" source="Rexroth EP 24 V: end of control 600 mA (Fig 2.7)"/>
  <param name="pump.fill_zero_bar" value="0" min="-1" max="50" source="[est] inlet pressure at which the pistons no longer fill (cavitating pump delivers nothing)"/>
  <param name="pump.fill_full_bar" value="3" min="-1" max="50" source="[est] inlet pressure above which the pistons fill completely"/>

  <!-- Charge pump and charge relief, eq. 2.16-2.19, 3.22 -->
  <param name="charge.displacement_cc" value="11.6" min="0" max="200" source="docs/design.md 6: RE 92003 A4VG 56 charge pump 11.6 cc"/>
  <param name="charge.pressure_bar" value="22" min="1" max="100" source="docs/design.md 6: typical 20-25 bar"/>
  <param name="charge.volumetric_efficiency" value="0.92" min="0.3" max="1" source="[est] internal gear pump at charge pressure"/>
  <param name="charge.friction_noload_Nm" value="0.5" min="0" max="100" source="[est] eq. 2.19 T0"/>
  <param name="charge.hydromechanical_efficiency" value="0.85" min="0.3" max="1" source="[est] gear pump at charge pressure"/>
  <param name="charge.relief_gain_lpm_per_bar" value="20" min="0.01" max="10000" source="[est] charge relief override 1-2 bar at full charge flow"/>
  <param name="makeup.cracking_pressure_bar" value="0.5" min="0" max="10" source="[est] make-up check valve cracking pressure"/>
  <param name="makeup.gain_lpm_per_bar" value="40" min="0.01" max="10000" source="[est] make-up check: full charge flow at ~1 bar"/>

  <!-- Cross-port relief valves (relief + check), eq. 3.22 -->
  <param name="relief.pressure_bar" value="420" min="10" max="1000" source="docs/design.md 6: [est] 420-450 typical"/>
  <param name="relief.gain_lpm_per_bar" value="30" min="0.01" max="10000" source="[est] ~4 bar override at full pump flow (120 L/min), full stiffness"/>
  <param name="valve.smoothing_bar" value="0.2" min="0.001" max="10" source="[est] width of the relief/check knee (softplus) for the Newton solve"/>

  <!-- Orifices, eq. 2.20-2.22 -->
  <param name="orifice.discharge_coefficient" value="0.7" min="0.1" max="1" source="Simscape orifice default Cd 0.7"/>
  <param name="orifice.critical_reynolds" value="12" min="1" max="10000" source="Simscape orifice default Re_crit 12 (eq. 2.21)"/>

  <!-- Flushing valve, sec. 2.3.6, eq. 2.23 -->
  <param name="flushing.shift_start_bar" value="8" min="0" max="100" source="docs/design.md 6: valve shifts at ~10 bar A-B"/>
  <param name="flushing.shift_full_bar" value="12" min="0.1" max="200" source="docs/design.md 6: valve shifts at ~10 bar A-B"/>
  <param name="flushing.time_constant_s" value="0.02" min="0.0001" max="10" source="[est] eq. 2.23 valve actuator 1/TimeConstant"/>
  <param name="flushing.spool_area_mm2" value="60" min="0" max="1000" source="[est] shuttle port fully open (d ~ 9 mm); without the orifice it drains more than the charge pump delivers"/>
  <param name="flushing.orifice_diameter_mm" value="1.6" min="0.1" max="50" source="docs/design.md 6: sized for ~6 L/min at charge pressure"/>
  <param name="flushing.orifice_enabled" value="1" min="0" max="1" source="thesis 2.6.2: 1 = orifice after the valve, 0 = removed"/>

  <!-- Differential-lock valve (flow divider), sec. 2.3.4, Fig 3.18, eq. 4.12 -->
  <param name="divider.position_manual" value="1" min="1" max="2" source="thesis 2.3.4: 1 = drive (balance orifice, differential), 2 = equal flow split"/>
  <param name="divider.division_error" value="0.02" min="0" max="0.2" source="docs/design.md 6: Bucher/Bost +-3 % (worst case), 2 % at full branch pressure difference"/>
  <param name="divider.error_pressure_ref_bar" value="100" min="1" max="1000" source="[est] branch pressure difference at which the error is tanh(1) of its maximum"/>
  <param name="divider.loss_a_bar" value="0" min="0" max="50" source="[est] eq. 4.12 a (Fig 3.18 supplier curve, no offset)"/>
  <param name="divider.loss_b_bar_per_lpm" value="0.03" min="0" max="10" source="[est] eq. 4.12 b; ~12 bar at 120 L/min with c"/>
  <param name="divider.loss_c_bar_per_lpm2" value="6e-4" min="1e-8" max="1" source="[est] eq. 4.12 c; ~12 bar at 120 L/min with b"/>
  <param name="divider.switch_time_s" value="0.04" min="0.001" max="1" source="[est] switching time of the lock's solenoid directional valve, 25-45 ms for DC solenoid valves of this size (e.g. Bosch Rexroth 4WE 6 data sheet RE 23178): the split goes from open to locked (and back) as a ramp over it, not in one step"/>
  <param name="divider.balance_orifice_diameter_mm" value="2.5" min="0.1" max="50" source="[est] sized for the inner/outer wheel difference at full steer"/>

  <!-- Wheel motors, eq. 2.27, 3.23-3.25 -->
  <param name="motor.max_displacement_cc" value="75" min="1" max="1000" source="thesis sec. 2.6.3"/>
  <param name="motor.min_displacement_cc" value="18" min="0" max="1000" source="docs/design.md 6: [est] so the AWD reaches ~27 km/h"/>
  <param name="motor.max_speed_rpm" value="5000" min="100" max="20000" source="[est] A6VM 80 class max speed at reduced displacement"/>
  <param name="motor.volumetric_efficiency" value="0.96" min="0.5" max="1" source="docs/design.md 6; at the nominal point below"/>
  <param name="motor.hydromechanical_efficiency" value="0.92" min="0.5" max="1" source="docs/design.md 6; at the nominal point below"/>
  <param name="motor.nominal_pressure_bar" value="400" min="10" max="1000" source="docs/design.md 6: 400 bar nominal"/>
  <param name="motor.nominal_speed_rpm" value="1500" min="10" max="20000" source="[est] motor speed at max displacement and full pump flow"/>
  <param name="motor.leakage_external_fraction" value="0.5" min="0" max="1" source="[est] share of motor leakage to the case"/>
  <param name="motor.friction_noload_Nm" value="2" min="0" max="1000" source="[est] no-load torque (thesis 2.6.3: motors give a minimum torque without load)"/>
  <param name="motor.friction_speed_threshold_rpm" value="10" min="0.01" max="1000" source="eq. 2.15 w_thresh"/>
  <param name="motor.rotor_inertia_kgm2" value="0.008" min="1e-5" max="10" source="[est] A6VM 80 class rotor (Rexroth data sheet order 0.008)"/>
  <param name="motor.displacement_rate_cc_per_s" value="80" min="0.1" max="10000" source="[est] pilot-pressure control: min to max in ~0.7 s"/>

  <!-- Hub planetary gearbox and freewheel clutch, sec. 2.3.3 -->
  <param name="hub.ratio" value="30" min="1" max="200" source="docs/design.md 6: [est] 25-40"/>
  <param name="hub.efficiency" value="0.96" min="0.5" max="1" source="[est] two-stage planetary 0.95-0.97"/>
  <param name="hub.efficiency_blend_power_W" value="200" min="1" max="1e5" source="[est] band over which the efficiency switches between driving and overrun"/>
  <param name="hub.clutch_capacity_Nm" value="20000" min="0" max="1e6" source="[est] wheel side, 1.2 x motor torque at 450 bar x ratio"/>
  <param name="hub.clutch_engage_pressure_bar" value="15" min="0.1" max="500" source="[est] freewheel clutch full pressure (below charge pressure)"/>
  <param name="hub.clutch_release_pressure_bar" value="6" min="0" max="500" source="[est] clutch open below this pressure (return spring)"/>
  <param name="hub.clutch_time_constant_s" value="0.1" min="0.001" max="10" source="[est] clutch fill through the control block (first-order)"/>
  <param name="hub.clutch_sync_radps" value="0.5" min="0.001" max="100" source="[est] motor-side slip under which the clutch locks"/>

  <!-- Numerics -->
  <param name="hydro.newton_max_iterations" value="30" min="15" max="200" source="[est] implicit pressure solve; min: 12 was the fewest every shipped scenario converged with, 8 failed (issue 26)"/>
  <param name="hydro.newton_tolerance_Pa" value="1e-3" min="1e-9" max="1e3" source="[est] pressure update at convergence (volume error C*tol per step)"/>
</params>
