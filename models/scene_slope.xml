<!-- 20 % grade: 12 m of flat ground at z = 0, then a plane tilted about y rising along +x
     (atan(0.2) = 0.19740 rad = 11.31 deg) from x = 12 m. Both are infinite half-spaces for
     collision, so the tyres meet whichever surface is higher; size only limits the drawing. -->
<mujoco model="grader_slope">
  <include file="grader.xml"/>

  <!-- the options every scenario runs with (src/sim/scene_builder.cpp; a test compares them):
       2 ms semi-implicit Euler step; elliptic cone: friction is heading-independent (docs/design.md
       section 7). No noslip iterations: the runs' tyre contacts are normal-only (condim 1), so they
       would have nothing to do there. With this file's condim-3 tyres alone in mujoco-simulate, a
       wheel-locked machine creeps down the grade on MuJoCo's friction (42 mm/s, measured with the
       earlier implicit step; noslip_iterations="10" stops it for a look in the viewer); the host's
       tyre model holds it (TyreContact.BrakedMachineHoldsOn20PercentGrade) -->
  <option timestep="0.002" integrator="Euler" cone="elliptic"/>
  <size nuserdata="0"/>
  <statistic center="12 0 2" extent="25"/>

  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="-120" elevation="-20" offwidth="1920" offheight="1080"/>
    <quality shadowsize="4096"/>
    <map znear="0.05" zfar="300"/>
  </visual>

  <asset>
    <texture name="skybox" type="skybox" builtin="gradient" rgb1="0.45 0.65 0.9" rgb2="0.95 0.97 1" width="512" height="3072"/>
    <!-- 1 m checker squares with edge lines, so motion over the ground is visible -->
    <texture name="ground_tex" type="2d" builtin="checker" rgb1="0.42 0.37 0.3" rgb2="0.5 0.45 0.37" mark="edge" markrgb="0.3 0.27 0.22" width="300" height="300"/>
    <material name="ground" texture="ground_tex" texrepeat="0.5 0.5" texuniform="true" reflectance="0.05"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 30" dir="0.3 0.2 -1" directional="true" diffuse="0.8 0.8 0.8" specular="0.2 0.2 0.2" castshadow="true"/>
    <!-- terrain: contype/conaffinity 1/1 (the tyre geoms carry the contact parameters, priority 1) -->
    <geom name="floor" type="plane" pos="-18 0 0" size="30 30 0.05" material="ground" contype="1" conaffinity="1" condim="3"/>
    <!-- slope: euler about y of -atan(0.2) turns the normal to (-0.196, 0, 0.981) -->
    <geom name="slope" type="plane" pos="51.2232 0 7.8446" euler="0 -0.19740 0" size="40 30 0.05" material="ground" contype="1" conaffinity="1" condim="3"/>
  </worldbody>
</mujoco>
