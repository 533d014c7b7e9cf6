<!--
  Six-wheel articulated motor grader (16 t class), MuJoCo 2.2.2 MJCF. The machine only; the
  scene files (scene_*.xml) include it and add terrain, light and options.

  Frame: x forward, y left, z up. rear_frame origin = tandem centre (midpoint of the two tandem
  pivots, at pivot = wheel-centre height), placed so the tyres start 5 mm above z = 0.
  Parameters: docs/design.md section 6 (16 000 kg, front share 30 %, wheelbase 6.1 m, tandem spacing
  1.52 m, track 2.5 m, CG height ~1.3 m, tyre 14.00-24: rolling radius 0.66 m, width 0.37 m).

  Names of bodies, joints, tendons, equalities, actuators, sites and tyre geoms are a contract
  with the host code: do not rename.

  Only the six tyre cylinders (class "tyre") collide; everything else is class "visual".
  Tyre contact: priority 1, so the tyre's condim/friction/solref/solimp win over any terrain geom.
  solref is in MuJoCo's direct form (-K, -B): with constant impedance d (solimp dmin = dmax) the
  normal constraint obeys a = (1-d) a0 - K r - B v, so K [1/s^2] and B [1/s] are mass-normalised
  (per unit of the contact's inverse-weight), not N/m; static deflection ~ (1-d) a0 / K.
-->
<mujoco model="grader">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <default class="grader">
      <joint type="hinge"/>
      <geom contype="0" conaffinity="0" density="0"/>
      <default class="visual">
        <!-- group 2: drawn, never collides, adds no mass (masses are <inertial> elements) -->
        <geom contype="0" conaffinity="0" group="2" density="0" material="paint"/>
        <default class="tread">
          <!-- black tread just inside the contact radius; the lugs reach 0.664 m -->
          <geom type="cylinder" size="0.645 0.185" zaxis="0 1 0" material="tyre"/>
        </default>
        <default class="sidewall">
          <geom type="cylinder" size="0.6 0.19" zaxis="0 1 0" material="sidewall"/>
        </default>
        <default class="rim">
          <geom type="cylinder" size="0.36 0.196" zaxis="0 1 0" material="rim"/>
        </default>
        <default class="hub">
          <geom type="cylinder" size="0.16 0.215" zaxis="0 1 0" material="steel"/>
        </default>
        <default class="bolt">
          <geom type="cylinder" size="0.035 0.205" zaxis="0 1 0" material="steel_dark"/>
        </default>
        <default class="lug">
          <geom type="box" size="0.045 0.09 0.012" material="tyre"/>
        </default>
      </default>
      <default class="tyre">
        <!-- 14.00-24: rolling radius 0.66 m, width 0.37 m. The collision shape is a sphere of the
             rolling radius (the visuals show the real tyre): it meets planes and boxes in exactly
             one contact at the bottom of the wheel, so the vertical stiffness per tyre does not
             depend on the terrain (a cylinder makes 2 rim contacts on a plane but 1 on a box,
             halving its stiffness on ramps; its rim-edge contact also carries a leaned wheel on
             one edge), and MuJoCo's sphere-box test is exact where the cylinder-box one (general
             convex) loses precision on large boxes.
             group 3 = collision group (hidden by default; the tread/lug visuals show the tyre).
             contype/conaffinity 1/1 meet terrain 1/1; tyre-tyre pairs are excluded below.
             solimp 0.5 0.5: constant impedance d = 0.5, so K and B below act as a linear
             spring-damper per contact (d = 0.5 keeps the bounce at ~0.7 of the physical
             frequency for the same static deflection; d near 1 makes the machine float).
             solref -K -B: K = 350 1/s^2 on the single contact gives a static deflection of
             ~2.3 cm front (23.5 kN) and ~2.7 cm rear (27.5 kN), i.e. ~1.0e6 N/m per tyre;
             B = 28 1/s gives zeta ~0.75 (B / 2 sqrt(K)). Measured by tools/check_model.cpp;
             the deflection scales as 1/K. -->
        <geom type="sphere" size="0.66" group="3" contype="1" conaffinity="1"
              condim="3" priority="1" friction="0.6 0.005 0.0001" density="0"
              solref="-350 -28" solimp="0.5 0.5 0.001 0.5 2" material="tyre"/>
      </default>
      <default class="wheel">
        <!-- wheel axle: no stiffness, bearing losses belong to the host's driveline -->
        <joint axis="0 1 0" damping="0"/>
      </default>
      <default class="tandem_pivot">
        <!-- tandem bogie rocks about y, +-15 deg; small damping only to calm the free swing -->
        <joint axis="0 1 0" range="-0.2618 0.2618" damping="500"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="paint" rgba="0.95 0.75 0.1 1" specular="0.4" shininess="0.4" reflectance="0.05"/>
    <material name="paint_dark" rgba="0.75 0.57 0.06 1" specular="0.3" shininess="0.3"/>
    <material name="tyre" rgba="0.06 0.06 0.06 1" specular="0.1" shininess="0.1"/>
    <material name="sidewall" rgba="0.14 0.14 0.14 1" specular="0.1" shininess="0.1"/>
    <material name="rim" rgba="0.95 0.75 0.1 1" specular="0.5" shininess="0.5"/>
    <material name="steel" rgba="0.55 0.56 0.58 1" specular="0.6" shininess="0.6"/>
    <material name="steel_dark" rgba="0.22 0.22 0.24 1" specular="0.4" shininess="0.4"/>
    <material name="moldboard" rgba="0.25 0.25 0.27 1" specular="0.5" shininess="0.5"/>
    <material name="cutting_edge" rgba="0.65 0.66 0.68 1" specular="0.8" shininess="0.8"/>
    <material name="glass" rgba="0.45 0.65 0.8 0.35" specular="0.9" shininess="0.9" reflectance="0.2"/>
    <material name="grille" rgba="0.08 0.08 0.09 1"/>
    <material name="lamp" rgba="1 0.95 0.8 1" emission="0.6"/>
    <material name="beacon" rgba="1 0.5 0.05 1" emission="0.5"/>
    <material name="tail" rgba="0.8 0.05 0.05 1" emission="0.3"/>
  </asset>

  <worldbody>
    <body name="rear_frame" childclass="grader" pos="0 0 0.665">
      <freejoint name="root"/>
      <site name="tandem_centre" pos="0 0 0" size="0.05" group="4"/>
      <!-- rear frame structure + transmission, pumps, tanks, hitch [est]; its x is the knob that
           sets the front-axle share to 30 % (CG 1.83 m ahead of the tandem centre) -->
      <inertial pos="1.322 0 0.735" mass="5400" diaginertia="1300 5800 6500"/>
      <camera name="track_side" mode="trackcom" pos="2.5 -13 2.5" xyaxes="1 0 0 0 0.2 1" fovy="45"/>
      <camera name="track_iso" mode="trackcom" pos="-8 -9 5.5" xyaxes="0.75 -0.66 0 0.27 0.31 0.91" fovy="45"/>
      <camera name="track_front" mode="trackcom" pos="16 -6 3.5" xyaxes="0.35 0.94 0 -0.15 0.06 0.99" fovy="40"/>

      <!-- frame rails, rear axle / final-drive housing between the tandem pivots -->
      <geom class="visual" type="box" pos="-0.75 0 0.285" size="1.85 0.45 0.2"/>
      <geom class="visual" type="cylinder" pos="0 0 0" size="0.2 0.93" zaxis="0 1 0" material="steel_dark"/>
      <geom class="visual" type="box" pos="0 0 0.05" size="0.35 0.32 0.3" material="steel_dark"/>
      <!-- articulation hitch (the front frame's vertical pin is at x = 1.0) -->
      <geom class="visual" type="box" pos="1.0 0 0.335" size="0.22 0.38 0.26"/>

      <body name="engine">
        <!-- 130 kW diesel + pump drive over the tandems, under the hood [est] -->
        <inertial pos="-1.0 0 1.185" mass="1200" diaginertia="181 481 500"/>
        <geom class="visual" type="box" pos="-1.3 0 1.085" size="1.0 0.62 0.55"/>
        <geom class="visual" type="box" pos="-1.3 0.626 0.985" size="0.55 0.005 0.22" material="grille"/>
        <geom class="visual" type="box" pos="-1.3 -0.626 0.985" size="0.55 0.005 0.22" material="grille"/>
        <geom class="visual" type="cylinder" fromto="-0.75 0.35 1.585 -0.75 0.35 2.285" size="0.065" material="steel_dark"/>
        <geom class="visual" type="cylinder" fromto="-1.0 -0.35 1.585 -1.0 -0.35 1.935" size="0.12" material="steel_dark"/>
      </body>

      <body name="counterweight">
        <!-- radiator + rear counterweight at the very rear [est] -->
        <inertial pos="-2.55 0 0.635" mass="1000" diaginertia="307 137 204"/>
        <geom class="visual" type="box" pos="-2.55 0 0.685" size="0.25 0.72 0.75"/>
        <geom class="visual" type="box" pos="-2.805 0 0.985" size="0.01 0.5 0.42" material="grille"/>
        <geom class="visual" type="box" pos="-2.805 0.6 1.285" size="0.01 0.07 0.05" material="tail"/>
        <geom class="visual" type="box" pos="-2.805 -0.6 1.285" size="0.01 0.07 0.05" material="tail"/>
        <geom class="visual" type="box" pos="-2.86 0 0.035" size="0.06 0.8 0.1" material="steel_dark"/>
      </body>

      <body name="cab">
        <!-- ROPS cab just ahead of the tandems, glass upper half [est] -->
        <inertial pos="0.3 0 1.435" mass="800" diaginertia="353 337 209"/>
        <geom class="visual" type="box" pos="0.3 0 0.86" size="0.6 0.68 0.325"/>
        <geom class="visual" type="box" pos="0.3 0 1.735" size="0.57 0.66 0.55" material="glass"/>
        <geom class="visual" type="box" pos="-0.28 0.66 1.735" size="0.04 0.04 0.55"/>
        <geom class="visual" type="box" pos="-0.28 -0.66 1.735" size="0.04 0.04 0.55"/>
        <geom class="visual" type="box" pos="0.88 0.66 1.735" size="0.04 0.04 0.55"/>
        <geom class="visual" type="box" pos="0.88 -0.66 1.735" size="0.04 0.04 0.55"/>
        <geom class="visual" type="box" pos="0.3 0 2.345" size="0.68 0.74 0.06"/>
        <geom class="visual" type="cylinder" pos="-0.1 0.5 2.455" size="0.07 0.05" material="beacon"/>
        <geom class="visual" type="box" pos="0.95 0.55 2.235" size="0.03 0.08 0.05" material="lamp"/>
        <geom class="visual" type="box" pos="0.95 -0.55 2.235" size="0.03 0.08 0.05" material="lamp"/>
      </body>

      <!-- left tandem bogie: wheels at x = +-0.76 (1.52 m spacing), housing inboard of the tyres -->
      <body name="tandem_left" pos="0 1.25 0">
        <joint name="tandem_left_pivot" class="tandem_pivot"/>
        <inertial pos="0 -0.32 0" mass="300" diaginertia="7 97 91"/>
        <geom class="visual" type="box" pos="0 -0.32 0" size="0.76 0.1 0.25"/>
        <geom class="visual" type="cylinder" pos="0.76 -0.32 0" size="0.25 0.1" zaxis="0 1 0"/>
        <geom class="visual" type="cylinder" pos="-0.76 -0.32 0" size="0.25 0.1" zaxis="0 1 0"/>
        <body name="wheel_rl_f" pos="0.76 0 0">
          <joint name="wheel_rl_f" class="wheel"/>
          <!-- wheel + tyre + rim; axle inertia given explicitly (not from the cylinder) -->
          <inertial pos="0 0 0" mass="250" diaginertia="35 65 35"/>
                <geom name="tyre_rl_f" class="tyre"/>
                <geom class="tread"/>
                <geom class="sidewall"/>
                <geom class="rim"/>
                <geom class="hub"/>
                <geom class="bolt" pos="0.1697 0 0.1697"/>
                <geom class="bolt" pos="-0.1697 0 0.1697"/>
                <geom class="bolt" pos="-0.1697 0 -0.1697"/>
                <geom class="bolt" pos="0.1697 0 -0.1697"/>
                <geom class="lug" pos="0 0.085 0.652" euler="0 0.0000 0"/>
                <geom class="lug" pos="0.326 -0.085 0.5646" euler="0 0.5236 0"/>
                <geom class="lug" pos="0.5646 0.085 0.326" euler="0 1.0472 0"/>
                <geom class="lug" pos="0.652 -0.085 0" euler="0 1.5708 0"/>
                <geom class="lug" pos="0.5646 0.085 -0.326" euler="0 2.0944 0"/>
                <geom class="lug" pos="0.326 -0.085 -0.5646" euler="0 2.6180 0"/>
                <geom class="lug" pos="0 0.085 -0.652" euler="0 3.1416 0"/>
                <geom class="lug" pos="-0.326 -0.085 -0.5646" euler="0 3.6652 0"/>
                <geom class="lug" pos="-0.5646 0.085 -0.326" euler="0 4.1888 0"/>
                <geom class="lug" pos="-0.652 -0.085 -0" euler="0 4.7124 0"/>
                <geom class="lug" pos="-0.5646 0.085 0.326" euler="0 5.2360 0"/>
                <geom class="lug" pos="-0.326 -0.085 0.5646" euler="0 5.7596 0"/>
        </body>
        <body name="wheel_rl_b" pos="-0.76 0 0">
          <joint name="wheel_rl_b" class="wheel"/>
          <inertial pos="0 0 0" mass="250" diaginertia="35 65 35"/>
                <geom name="tyre_rl_b" class="tyre"/>
                <geom class="tread"/>
                <geom class="sidewall"/>
                <geom class="rim"/>
                <geom class="hub"/>
                <geom class="bolt" pos="0.1697 0 0.1697"/>
                <geom class="bolt" pos="-0.1697 0 0.1697"/>
                <geom class="bolt" pos="-0.1697 0 -0.1697"/>
                <geom class="bolt" pos="0.1697 0 -0.1697"/>
                <geom class="lug" pos="0 0.085 0.652" euler="0 0.0000 0"/>
                <geom class="lug" pos="0.326 -0.085 0.5646" euler="0 0.5236 0"/>
                <geom class="lug" pos="0.5646 0.085 0.326" euler="0 1.0472 0"/>
                <geom class="lug" pos="0.652 -0.085 0" euler="0 1.5708 0"/>
                <geom class="lug" pos="0.5646 0.085 -0.326" euler="0 2.0944 0"/>
                <geom class="lug" pos="0.326 -0.085 -0.5646" euler="0 2.6180 0"/>
                <geom class="lug" pos="0 0.085 -0.652" euler="0 3.1416 0"/>
                <geom class="lug" pos="-0.326 -0.085 -0.5646" euler="0 3.6652 0"/>
                <geom class="lug" pos="-0.5646 0.085 -0.326" euler="0 4.1888 0"/>
                <geom class="lug" pos="-0.652 -0.085 -0" euler="0 4.7124 0"/>
                <geom class="lug" pos="-0.5646 0.085 0.326" euler="0 5.2360 0"/>
                <geom class="lug" pos="-0.326 -0.085 0.5646" euler="0 5.7596 0"/>
        </body>
      </body>

      <body name="tandem_right" pos="0 -1.25 0">
        <joint name="tandem_right_pivot" class="tandem_pivot"/>
        <inertial pos="0 0.32 0" mass="300" diaginertia="7 97 91"/>
        <geom class="visual" type="box" pos="0 0.32 0" size="0.76 0.1 0.25"/>
        <geom class="visual" type="cylinder" pos="0.76 0.32 0" size="0.25 0.1" zaxis="0 1 0"/>
        <geom class="visual" type="cylinder" pos="-0.76 0.32 0" size="0.25 0.1" zaxis="0 1 0"/>
        <body name="wheel_rr_f" pos="0.76 0 0">
          <joint name="wheel_rr_f" class="wheel"/>
          <inertial pos="0 0 0" mass="250" diaginertia="35 65 35"/>
                <geom name="tyre_rr_f" class="tyre"/>
                <geom class="tread"/>
                <geom class="sidewall"/>
                <geom class="rim"/>
                <geom class="hub"/>
                <geom class="bolt" pos="0.1697 0 0.1697"/>
                <geom class="bolt" pos="-0.1697 0 0.1697"/>
                <geom class="bolt" pos="-0.1697 0 -0.1697"/>
                <geom class="bolt" pos="0.1697 0 -0.1697"/>
                <geom class="lug" pos="0 0.085 0.652" euler="0 0.0000 0"/>
                <geom class="lug" pos="0.326 -0.085 0.5646" euler="0 0.5236 0"/>
                <geom class="lug" pos="0.5646 0.085 0.326" euler="0 1.0472 0"/>
                <geom class="lug" pos="0.652 -0.085 0" euler="0 1.5708 0"/>
                <geom class="lug" pos="0.5646 0.085 -0.326" euler="0 2.0944 0"/>
                <geom class="lug" pos="0.326 -0.085 -0.5646" euler="0 2.6180 0"/>
                <geom class="lug" pos="0 0.085 -0.652" euler="0 3.1416 0"/>
                <geom class="lug" pos="-0.326 -0.085 -0.5646" euler="0 3.6652 0"/>
                <geom class="lug" pos="-0.5646 0.085 -0.326" euler="0 4.1888 0"/>
                <geom class="lug" pos="-0.652 -0.085 -0" euler="0 4.7124 0"/>
                <geom class="lug" pos="-0.5646 0.085 0.326" euler="0 5.2360 0"/>
                <geom class="lug" pos="-0.326 -0.085 0.5646" euler="0 5.7596 0"/>
        </body>
        <body name="wheel_rr_b" pos="-0.76 0 0">
          <joint name="wheel_rr_b" class="wheel"/>
          <inertial pos="0 0 0" mass="250" diaginertia="35 65 35"/>
                <geom name="tyre_rr_b" class="tyre"/>
                <geom class="tread"/>
                <geom class="sidewall"/>
                <geom class="rim"/>
                <geom class="hub"/>
                <geom class="bolt" pos="0.1697 0 0.1697"/>
                <geom class="bolt" pos="-0.1697 0 0.1697"/>
                <geom class="bolt" pos="-0.1697 0 -0.1697"/>
                <geom class="bolt" pos="0.1697 0 -0.1697"/>
                <geom class="lug" pos="0 0.085 0.652" euler="0 0.0000 0"/>
                <geom class="lug" pos="0.326 -0.085 0.5646" euler="0 0.5236 0"/>
                <geom class="lug" pos="0.5646 0.085 0.326" euler="0 1.0472 0"/>
                <geom class="lug" pos="0.652 -0.085 0" euler="0 1.5708 0"/>
                <geom class="lug" pos="0.5646 0.085 -0.326" euler="0 2.0944 0"/>
                <geom class="lug" pos="0.326 -0.085 -0.5646" euler="0 2.6180 0"/>
                <geom class="lug" pos="0 0.085 -0.652" euler="0 3.1416 0"/>
                <geom class="lug" pos="-0.326 -0.085 -0.5646" euler="0 3.6652 0"/>
                <geom class="lug" pos="-0.5646 0.085 -0.326" euler="0 4.1888 0"/>
                <geom class="lug" pos="-0.652 -0.085 -0" euler="0 4.7124 0"/>
                <geom class="lug" pos="-0.5646 0.085 0.326" euler="0 5.2360 0"/>
                <geom class="lug" pos="-0.326 -0.085 0.5646" euler="0 5.7596 0"/>
        </body>
      </body>

      <!-- front frame: the arched "gooseneck" main frame from the articulation to the front axle.
           Its coordinates are x_f = x - 1.0 (origin on the articulation pin). -->
      <body name="front_frame" pos="1.0 0 0">
        <!-- articulation: vertical pin 1.0 m ahead of the tandem centre, +-25 deg. Damping 5e5:
             zeta ~0.95 with kp 1e6 and ~7e4 kg m^2 of front frame about the pin (free in air) -->
        <joint name="articulation" axis="0 0 1" range="-0.4363 0.4363" damping="5e5"/>
        <!-- box-section frame with the heavy nose and push block [est] -->
        <inertial pos="3.2 0 1.285" mass="2800" diaginertia="291 6067 5890"/>
        <geom class="visual" type="box" pos="0.15 0 0.335" size="0.2 0.3 0.28"/>
        <geom class="visual" type="box" material="paint" pos="0.75 0 0.885" size="0.8306 0.28 0.22" euler="0 -0.6857 0"/>
        <geom class="visual" type="box" pos="2.75 0 1.335" size="1.6 0.28 0.24"/>
        <geom class="visual" type="box" material="paint" pos="4.65 0 0.91" size="0.739 0.26 0.22" euler="0 0.7568 0"/>
        <geom class="visual" type="box" pos="5.15 0 0.385" size="0.3 0.35 0.25"/>
        <geom class="visual" type="box" pos="5.55 0 0.285" size="0.1 0.7 0.3"/>
        <geom class="visual" type="box" pos="5.3 0.3 0.685" size="0.05 0.1 0.06" material="lamp"/>
        <geom class="visual" type="box" pos="5.3 -0.3 0.685" size="0.05 0.1 0.06" material="lamp"/>
        <!-- lift-cylinder bracket on top of the frame and the two blade-lift cylinders -->
        <geom class="visual" type="box" pos="2.3 0 1.635" size="0.15 0.55 0.08"/>
        <geom class="visual" type="cylinder" fromto="2.3 0.5 1.585 2.45 0.72 0.885" size="0.075" material="paint_dark"/>
        <geom class="visual" type="cylinder" fromto="2.45 0.72 0.935 2.55 0.8 0.385" size="0.04" material="steel"/>
        <geom class="visual" type="cylinder" fromto="2.3 -0.5 1.585 2.45 -0.72 0.885" size="0.075" material="paint_dark"/>
        <geom class="visual" type="cylinder" fromto="2.45 -0.72 0.935 2.55 -0.8 0.385" size="0.04" material="steel"/>

        <body name="drawbar">
          <!-- A-frame drawbar from the ball at the nose back to the circle [est] -->
          <inertial pos="3.7 0 0.285" mass="400" diaginertia="67 210 274"/>
          <geom class="visual" type="sphere" pos="4.9 0 0.285" size="0.13" material="steel_dark"/>
          <geom class="visual" type="capsule" fromto="4.9 0 0.285 2.6 0.8 0.335" size="0.09"/>
          <geom class="visual" type="capsule" fromto="4.9 0 0.285 2.6 -0.8 0.335" size="0.09"/>
          <geom class="visual" type="capsule" fromto="2.6 0.8 0.335 2.6 -0.8 0.335" size="0.09"/>
        </body>

        <body name="circle">
          <!-- toothed turntable ring under the drawbar, about mid-wheelbase [est] -->
          <inertial pos="2.2 0 0.195" mass="700" diaginertia="127 127 253"/>
          <geom class="visual" type="cylinder" pos="2.2 0 0.195" size="0.88 0.045" material="steel_dark"/>
          <geom class="visual" type="cylinder" pos="2.2 0 0.2" size="0.74 0.05"/>
        </body>

        <!-- moldboard: 3.7 m x 0.6 m, yawed 0.3 rad (17 deg), cutting edge 5 cm above the ground.
             Origin on the middle of the cutting edge. Visual only: it never touches the terrain. -->
        <body name="moldboard" pos="2.05 0 -0.615" euler="0 0 0.3">
          <site name="blade_edge" pos="0 0 0" size="0.05" group="4"/>
          <inertial pos="-0.12 0 0.3" mass="960" diaginertia="1125 36 1103"/>
          <geom class="visual" type="box" material="moldboard" pos="-0.06 0 0.11" size="0.012 1.85 0.1353" euler="0 -0.4993 0"/>
          <geom class="visual" type="box" material="moldboard" pos="-0.14 0 0.32" size="0.012 1.85 0.112" euler="0 -0.1974 0"/>
          <geom class="visual" type="box" material="moldboard" pos="-0.13 0 0.51" size="0.012 1.85 0.1049" euler="0 0.3218 0"/>
          <geom class="visual" type="box" pos="-0.015 0 0.035" size="0.014 1.86 0.035" euler="0 -0.4993 0" material="cutting_edge"/>
          <geom class="visual" type="box" pos="-0.08 1.865 0.3" size="0.09 0.015 0.3" material="steel_dark"/>
          <geom class="visual" type="box" pos="-0.08 -1.865 0.3" size="0.09 0.015 0.3" material="steel_dark"/>
          <geom class="visual" type="box" pos="-0.26 0 0.36" size="0.07 1.6 0.11" material="paint_dark"/>
          <geom class="visual" type="capsule" fromto="-0.24 0.6 0.42 0.1 0.6 0.78" size="0.06"/>
          <geom class="visual" type="capsule" fromto="-0.24 -0.6 0.42 0.1 -0.6 0.78" size="0.06"/>
        </body>

        <!-- front axle under the nose, 6.1 m ahead of the tandem centre (wheelbase) -->
        <body name="front_axle" pos="5.1 0 0">
          <!-- axle oscillation about x, +-16 deg -->
          <joint name="axle_oscillation" axis="1 0 0" range="-0.2793 0.2793" damping="2000"/>
          <inertial pos="0 0 0" mass="400" diaginertia="163 8 163"/>
          <geom class="visual" type="box" pos="0 0 0" size="0.12 1.0 0.1"/>
          <geom class="visual" type="cylinder" pos="0 0 0.05" size="0.14 0.22" zaxis="1 0 0" material="steel_dark"/>
          <body name="lean_fl" pos="0 1.25 0">
            <!-- wheel lean about x, +-18 deg; pivot on the wheel centre. Damping 2500: zeta ~0.9
                 with kp 5e4 and ~40 kg m^2 (wheel + knuckle about x) -->
            <joint name="lean_fl" axis="1 0 0" range="-0.3142 0.3142" damping="2500"/>
            <inertial pos="0 -0.3 0" mass="60" diaginertia="3 3 3"/>
            <geom class="visual" type="box" pos="0 -0.3 0" size="0.08 0.07 0.28"/>
            <body name="knuckle_fl">
              <!-- steering knuckle, kingpin vertical through the wheel centre, +-45 deg; damping as
                   for lean (~40 kg m^2 about the kingpin) -->
              <joint name="steer_fl" axis="0 0 1" range="-0.7854 0.7854" damping="2500"/>
              <inertial pos="0 -0.2 0" mass="60" diaginertia="4 4 4"/>
              <geom class="visual" type="box" pos="0 -0.24 0" size="0.1 0.05 0.2" material="paint_dark"/>
              <body name="wheel_fl">
                <joint name="wheel_fl" class="wheel"/>
                <inertial pos="0 0 0" mass="250" diaginertia="35 65 35"/>
                      <geom name="tyre_fl" class="tyre"/>
                      <geom class="tread"/>
                      <geom class="sidewall"/>
                      <geom class="rim"/>
                      <geom class="hub"/>
                      <geom class="bolt" pos="0.1697 0 0.1697"/>
                      <geom class="bolt" pos="-0.1697 0 0.1697"/>
                      <geom class="bolt" pos="-0.1697 0 -0.1697"/>
                      <geom class="bolt" pos="0.1697 0 -0.1697"/>
                      <geom class="lug" pos="0 0.085 0.652" euler="0 0.0000 0"/>
                      <geom class="lug" pos="0.326 -0.085 0.5646" euler="0 0.5236 0"/>
                      <geom class="lug" pos="0.5646 0.085 0.326" euler="0 1.0472 0"/>
                      <geom class="lug" pos="0.652 -0.085 0" euler="0 1.5708 0"/>
                      <geom class="lug" pos="0.5646 0.085 -0.326" euler="0 2.0944 0"/>
                      <geom class="lug" pos="0.326 -0.085 -0.5646" euler="0 2.6180 0"/>
                      <geom class="lug" pos="0 0.085 -0.652" euler="0 3.1416 0"/>
                      <geom class="lug" pos="-0.326 -0.085 -0.5646" euler="0 3.6652 0"/>
                      <geom class="lug" pos="-0.5646 0.085 -0.326" euler="0 4.1888 0"/>
                      <geom class="lug" pos="-0.652 -0.085 -0" euler="0 4.7124 0"/>
                      <geom class="lug" pos="-0.5646 0.085 0.326" euler="0 5.2360 0"/>
                      <geom class="lug" pos="-0.326 -0.085 0.5646" euler="0 5.7596 0"/>
              </body>
            </body>
          </body>
          <body name="lean_fr" pos="0 -1.25 0">
            <joint name="lean_fr" axis="1 0 0" range="-0.3142 0.3142" damping="2500"/>
            <inertial pos="0 0.3 0" mass="60" diaginertia="3 3 3"/>
            <geom class="visual" type="box" pos="0 0.3 0" size="0.08 0.07 0.28"/>
            <body name="knuckle_fr">
              <joint name="steer_fr" axis="0 0 1" range="-0.7854 0.7854" damping="2500"/>
              <inertial pos="0 0.2 0" mass="60" diaginertia="4 4 4"/>
              <geom class="visual" type="box" pos="0 0.24 0" size="0.1 0.05 0.2" material="paint_dark"/>
              <body name="wheel_fr">
                <joint name="wheel_fr" class="wheel"/>
                <inertial pos="0 0 0" mass="250" diaginertia="35 65 35"/>
                      <geom name="tyre_fr" class="tyre"/>
                      <geom class="tread"/>
                      <geom class="sidewall"/>
                      <geom class="rim"/>
                      <geom class="hub"/>
                      <geom class="bolt" pos="0.1697 0 0.1697"/>
                      <geom class="bolt" pos="-0.1697 0 0.1697"/>
                      <geom class="bolt" pos="-0.1697 0 -0.1697"/>
                      <geom class="bolt" pos="0.1697 0 -0.1697"/>
                      <geom class="lug" pos="0 0.085 0.652" euler="0 0.0000 0"/>
                      <geom class="lug" pos="0.326 -0.085 0.5646" euler="0 0.5236 0"/>
                      <geom class="lug" pos="0.5646 0.085 0.326" euler="0 1.0472 0"/>
                      <geom class="lug" pos="0.652 -0.085 0" euler="0 1.5708 0"/>
                      <geom class="lug" pos="0.5646 0.085 -0.326" euler="0 2.0944 0"/>
                      <geom class="lug" pos="0.326 -0.085 -0.5646" euler="0 2.6180 0"/>
                      <geom class="lug" pos="0 0.085 -0.652" euler="0 3.1416 0"/>
                      <geom class="lug" pos="-0.326 -0.085 -0.5646" euler="0 3.6652 0"/>
                      <geom class="lug" pos="-0.5646 0.085 -0.326" euler="0 4.1888 0"/>
                      <geom class="lug" pos="-0.652 -0.085 -0" euler="0 4.7124 0"/>
                      <geom class="lug" pos="-0.5646 0.085 0.326" euler="0 5.2360 0"/>
                      <geom class="lug" pos="-0.326 -0.085 0.5646" euler="0 5.7596 0"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <!-- tandem wheels are siblings 1.52 m apart (0.2 m gap): never let them touch each other -->
    <exclude body1="wheel_rl_f" body2="wheel_rl_b"/>
    <exclude body1="wheel_rr_f" body2="wheel_rr_b"/>
  </contact>

  <equality>
    <!-- tandem chain drive: back wheel turns with the front wheel (1:1 sprockets) -->
    <joint name="chain_left" joint1="wheel_rl_b" joint2="wheel_rl_f" polycoef="0 1 0 0 0" solref="0.01 1"/>
    <joint name="chain_right" joint1="wheel_rr_b" joint2="wheel_rr_f" polycoef="0 1 0 0 0" solref="0.01 1"/>
  </equality>

  <tendon>
    <!-- drive through wheel + bogie pivot: the reaction goes into the rear frame at the pivot,
         as the tandem's input sprocket does (docs/design.md section 7) -->
    <fixed name="drive_left">
      <joint joint="wheel_rl_f" coef="1"/>
      <joint joint="tandem_left_pivot" coef="1"/>
    </fixed>
    <fixed name="drive_right">
      <joint joint="wheel_rr_f" coef="1"/>
      <joint joint="tandem_right_pivot" coef="1"/>
    </fixed>
  </tendon>

  <actuator>
    <!-- hydraulic cylinders as position servos (ctrl = target angle, rad); the joint damping above
         keeps them from ringing. Stiffness: articulation 1e6 N m/rad (2e5 let it overshoot by
         0.1 rad in a 3 m/s turn); steer/lean 5e4 N m/rad (2e4 left lean 0.06 rad off target
         with the tyre load on one cylinder edge). -->
    <position name="articulation" joint="articulation" kp="1e6" ctrlrange="-0.436 0.436"/>
    <position name="steer_fl" joint="steer_fl" kp="5e4" ctrlrange="-0.785 0.785"/>
    <position name="steer_fr" joint="steer_fr" kp="5e4" ctrlrange="-0.785 0.785"/>
    <position name="lean_fl" joint="lean_fl" kp="5e4" ctrlrange="-0.314 0.314"/>
    <position name="lean_fr" joint="lean_fr" kp="5e4" ctrlrange="-0.314 0.314"/>
    <!-- drive and brake torques in N m at the wheel (ctrl = torque), set by the host each step -->
    <motor name="drive_fl" joint="wheel_fl" gear="1" ctrllimited="false"/>
    <motor name="drive_fr" joint="wheel_fr" gear="1" ctrllimited="false"/>
    <motor name="drive_left" tendon="drive_left" gear="1" ctrllimited="false"/>
    <motor name="drive_right" tendon="drive_right" gear="1" ctrllimited="false"/>
    <motor name="brake_rl_f" joint="wheel_rl_f" gear="1" ctrllimited="false"/>
    <motor name="brake_rl_b" joint="wheel_rl_b" gear="1" ctrllimited="false"/>
    <motor name="brake_rr_f" joint="wheel_rr_f" gear="1" ctrllimited="false"/>
    <motor name="brake_rr_b" joint="wheel_rr_b" gear="1" ctrllimited="false"/>
    <motor name="brake_fl" joint="wheel_fl" gear="1" ctrllimited="false"/>
    <motor name="brake_fr" joint="wheel_fr" gear="1" ctrllimited="false"/>
  </actuator>
</mujoco>
