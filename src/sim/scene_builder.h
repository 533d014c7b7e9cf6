#pragma once
// Builds the MuJoCo scene for a scenario: the machine (models/grader.xml) on the scenario's
// terrain, and places the machine on it.
#include <mujoco/mujoco.h>

#include <string>

#include "scenario/scenario.h"
#include "sim/machine_mjcf.h"

namespace gs {

// MJCF text of the scene (for inspection: `grader-sim scene X.xml` writes it), including the
// machine file as it is: it opens in mujoco-simulate with every geom.
// With a ramp or profile, roadFile names the heights file (roadHeightsBin) the hfield reads; empty:
// the printed scene's hfield is level, and a comment in it says so.
std::string buildSceneXml(const Scenario& sc, const std::string& modelsDir, const std::string& roadFile = "");
// The road's heights in MuJoCo's custom hfield format; empty for terrain without a road.
std::string roadHeightsBin(const Scenario& sc);

// Compiles the scene with the machine as `which` needs it (machine_mjcf.h): the physics model
// unless asked for the visual one. Throws InputError if MuJoCo rejects it. Caller owns the model.
mjModel* compileScene(const Scenario& sc, const std::string& modelsDir,
                      MachineModel which = MachineModel::Physics);

// The contact parameters of the model's predefined pairs (the physics model's tyre-terrain
// pairs), as MuJoCo's dynamic collision would mix them from the two geoms: the higher priority
// geom's condim, solref, solimp and friction; the larger margin and gap. compileScene calls it;
// call it again after changing a paired geom's contact parameters.
void setPairsFromGeoms(mjModel* m);

// Height of the terrain surface at x (tandem-centre track), for the initial placement and tests.
double terrainHeight(const TerrainSpec& t, double x_m);
// Terrain pitch angle at x [rad], positive = rising along +x.
double terrainPitch(const TerrainSpec& t, double x_m);

}  // namespace gs
