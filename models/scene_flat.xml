<!-- Flat, firm ground at z = 0 with the grader at rest on it. -->
<mujoco model="grader_flat">
  <include file="grader.xml"/>

  <!-- the options every scenario runs with (src/sim/scene_builder.cpp; a test compares them):
       2 ms semi-implicit Euler step; elliptic cone: friction is heading-independent (docs/design.md section 7) -->
  <option timestep="0.002" integrator="Euler" cone="elliptic"/>
  <size nuserdata="0"/>
  <statistic center="2.5 0 1.2" extent="12"/>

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
    <geom name="floor" type="plane" size="0 0 0.05" material="ground" contype="1" conaffinity="1" condim="3"/>
  </worldbody>
</mujoco>
