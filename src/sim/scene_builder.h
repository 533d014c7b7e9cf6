#pragma once
// Builds the MuJoCo scene for a scenario: the machine (models/grader.xml, included unchanged) on
// the scenario's terrain, and places the machine on it.
#include <mujoco/mujoco.h>

#include <string>

#include "scenario/scenario.h"

namespace gs {

// MJCF text of the scene (for inspection: `grader-sim scene X.xml` writes it).
std::string buildSceneXml(const Scenario& sc, const std::string& modelsDir);

// Compiles the scene; throws InputError if MuJoCo rejects it. Caller owns the model.
mjModel* compileScene(const Scenario& sc, const std::string& modelsDir);

// Height of the terrain surface at x (tandem-centre track), for the initial placement and tests.
double terrainHeight(const TerrainSpec& t, double x_m);
// Terrain pitch angle at x [rad], positive = rising along +x.
double terrainPitch(const TerrainSpec& t, double x_m);

}  // namespace gs
