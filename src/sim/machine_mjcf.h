#pragma once
// The machine's MJCF (models/grader.xml) as the two models compiled from it need it. One file is
// the only source; the physics model is that file without the geoms of class "visual" (and of the
// classes defined inside it: tread, lug, bolt, ...). Those are drawn only: they never collide and
// carry no mass (the bodies' masses are <inertial> elements), yet MuJoCo would compute their
// frames and pass them through collision every step (184 of its 190 geoms; a third of a step).
#include <string>

namespace gs {

enum class MachineModel {
  Physics,  // without the drawn-only geoms: what the simulation steps
  Visual,   // every geom of the file: what the renderer draws (posed from the physics state)
};

// The MJCF text of `path` for `which`. Throws InputError naming the file when it is missing or
// not XML, and with its line when a geom of a drawn-only class is made to collide or weigh
// (contype, conaffinity, density or mass not 0): leaving that out would change the physics.
std::string machineXml(const std::string& path, MachineModel which);

}  // namespace gs
