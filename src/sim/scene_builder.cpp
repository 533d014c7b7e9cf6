#include "sim/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/input_error.h"
#include "sim/drive_registry.h"

namespace gs {

namespace {

double gradeAngle(const TerrainSpec& t) { return std::atan(t.grade_percent / 100.0); }

// Boxes whose top faces run from (x0, z0) to (x1, z1) in the x-z plane, `halfWidth` wide in y,
// reaching `depth` below the lower end. Split into pieces of at most `piece` metres: MuJoCo's
// general convex collision (cylinder-box) loses precision on boxes far larger than the wheel.
void topFacedBoxes(std::ostringstream& os, std::vector<std::string>& names, const std::string& name, double x0,
                   double z0, double x1, double z1, double halfWidth, double depth, double piece) {
  const int n = std::max(1, static_cast<int>(std::ceil((x1 - x0) / piece)));
  for (int k = 0; k < n; ++k) {
    const double xa = x0 + (x1 - x0) * k / n, xb = x0 + (x1 - x0) * (k + 1) / n;
    const double za = z0 + (z1 - z0) * k / n, zb = z0 + (z1 - z0) * (k + 1) / n;
    const double dx = xb - xa, dz = zb - za;
    const double len = std::hypot(dx, dz);
    const double a = std::atan2(dz, dx);  // MuJoCo's rotation about +y lowers +x: use -a
    const double thickness = std::fabs(dz) + depth;
    const double nx = -std::sin(a), nz = std::cos(a);  // the top face's normal
    const double cx = 0.5 * (xa + xb) - nx * thickness / 2, cz = 0.5 * (za + zb) - nz * thickness / 2;
    names.push_back(name + "_" + std::to_string(k));
    os << "    <geom name=\"" << names.back() << "\" type=\"box\" class=\"terrain\" pos=\"" << cx
       << " 0 " << cz << "\" size=\"" << len / 2 << " " << halfWidth << " " << thickness / 2
       << "\" euler=\"0 " << -a << " 0\"/>\n";
  }
}

}  // namespace

double terrainPitch(const TerrainSpec& t, double x) {
  switch (t.type) {
    case TerrainType::Slope: return gradeAngle(t);
    case TerrainType::Ramp:
      if (x >= t.flat_m && x < t.flat_m + t.slope_m) return gradeAngle(t);
      if (x >= t.flat_m + t.slope_m + t.top_m && x < t.flat_m + 2 * t.slope_m + t.top_m)
        return -gradeAngle(t);
      return 0.0;
    default: return 0.0;
  }
}

double terrainHeight(const TerrainSpec& t, double x) {
  const double g = t.grade_percent / 100.0;
  switch (t.type) {
    case TerrainType::Slope: return g * x;
    case TerrainType::Ramp: {
      // Up the slope, along the top, down again at the same grade, then level ground.
      const double x1 = t.flat_m + t.slope_m, x2 = x1 + t.top_m, x3 = x2 + t.slope_m;
      if (x < t.flat_m || x >= x3) return 0.0;
      if (x < x1) return g * (x - t.flat_m);
      if (x < x2) return g * t.slope_m;
      return g * (x3 - x);
    }
    default: return 0.0;
  }
}

namespace {

// The solver options of every scene, the shipped scene files' too (a test compares them).
// Semi-implicit Euler: MuJoCo 2.2.2 integrates joint damping implicitly in it, which is where this
// machine is stiff (articulation, lean and steer dampers); "implicit" adds only the velocity
// derivatives of actuators and passive forces, and the position servos and motors have none. Every
// physics check was made with it. The cone only shapes MuJoCo's own friction: the runs have none
// (tyre and terrain contacts are normal-only), so elliptic and pyramidal give the same bytes, and
// elliptic keeps a scene file's friction independent of the heading in mujoco-simulate.
constexpr const char* kSceneOptions = "integrator=\"Euler\" cone=\"elliptic\"";
// The physics model collides only its predefined pairs, every tyre against every terrain geom
// (the only geoms that collide: grader.xml, the terrain class): MuJoCo skips its broad phase and
// its tests of pairs that cannot touch (the tyres against each other across the machine). The
// visual model and `grader-sim scene` keep dynamic collision, so a scene file stays editable.
constexpr const char* kPhysicsCollision = " collision=\"predefined\"";
// grader.xml's contract: the six tyre collision geoms.
constexpr const char* kTyreGeoms[] = {"tyre_fl", "tyre_fr", "tyre_rl_f", "tyre_rl_b", "tyre_rr_f", "tyre_rr_b"};

// The scene with `machineFile` as its include. The physics model gets no textures: they are drawn
// only, and MuJoCo builds their pixels at compile time (the two here were 90 % of a compile).
std::string sceneXml(const Scenario& sc, const std::string& machineFile, MachineModel which) {
  const bool visual = which == MachineModel::Visual;
  const double L = sc.params.get("terrain.ground_size_m");
  std::ostringstream os;
  os.precision(10);
  os << "<mujoco model=\"" << sc.name << "\">\n"
     << "  <include file=\"" << machineFile << "\"/>\n"
     << "  <option timestep=\"" << sc.timestep_s << "\" " << kSceneOptions << (visual ? "" : kPhysicsCollision) << "/>\n"
     << "  <size nuserdata=\"" << frontDriveStateSize(sc.hydraulics) << "\"/>\n"
     << "  <visual><headlight ambient=\"0.3 0.3 0.3\" diffuse=\"0.5 0.5 0.5\"/><quality shadowsize=\"4096\"/></visual>\n"
     << "  <asset>\n";
  if (visual)
    os << "    <texture name=\"scene_sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.55 0.7 0.9\" rgb2=\"0.95 0.95 1\" width=\"512\" height=\"512\"/>\n"
       << "    <texture name=\"scene_ground\" type=\"2d\" builtin=\"checker\" rgb1=\"0.62 0.52 0.38\" rgb2=\"0.55 0.46 0.33\" mark=\"edge\" markrgb=\"0.4 0.33 0.24\" width=\"512\" height=\"512\"/>\n";
  os << "    <material name=\"scene_ground\"" << (visual ? " texture=\"scene_ground\" texrepeat=\"0.5 0.5\" texuniform=\"true\"" : "")
     << " reflectance=\"0\"/>\n"
     << "  </asset>\n"
     << "  <default><default class=\"terrain\"><geom material=\"scene_ground\" contype=\"1\" conaffinity=\"1\" condim=\"1\"/></default></default>\n"
     << "  <worldbody>\n";
  if (visual)  // drawn only; MuJoCo poses every light each step
    os << "    <light name=\"sun\" directional=\"true\" pos=\"0 0 50\" dir=\"-0.3 0.2 -1\" castshadow=\"true\" diffuse=\"0.7 0.7 0.7\"/>\n";
  std::vector<std::string> terrain = {"ground"};  // the geoms of class terrain, for the pairs
  switch (sc.terrain.type) {
    case TerrainType::Flat:
      os << "    <geom name=\"ground\" type=\"plane\" class=\"terrain\" size=\"" << L << " " << L << " 1\"/>\n";
      break;
    case TerrainType::Slope: {
      const double a = gradeAngle(sc.terrain);
      os << "    <geom name=\"ground\" type=\"plane\" class=\"terrain\" size=\"" << L << " " << L
         << " 1\" euler=\"0 " << -a << " 0\"/>\n";
      break;
    }
    case TerrainType::Ramp: {
      const TerrainSpec& t = sc.terrain;
      const double x0 = t.flat_m, x1 = x0 + t.slope_m, x2 = x1 + t.top_m, x3 = x2 + t.slope_m;
      const double h = terrainHeight(t, x1);
      const double w = sc.params.get("terrain.ramp_half_width_m");
      const double piece = sc.params.get("terrain.box_piece_m");
      // Level ground everywhere (a plane), the ramp built on it from boxes. A descending ramp
      // (negative grade) is a cut: its boxes would be below the plane, so the plane drops.
      const double base = std::min(0.0, h);
      os << "    <geom name=\"ground\" type=\"plane\" class=\"terrain\" pos=\"0 0 " << base
         << "\" size=\"" << L << " " << L << " 1\"/>\n";
      if (h < 0) topFacedBoxes(os, terrain, "ramp_start", -L, 0, x0, 0, w, -h + 1, piece);
      topFacedBoxes(os, terrain, "ramp_up", x0, 0, x1, h, w, 1, piece);
      topFacedBoxes(os, terrain, "ramp_top", x1, h, x2, h, w, h > 0 ? h + 1 : 1, piece);
      topFacedBoxes(os, terrain, "ramp_down", x2, h, x3, 0, w, 1, piece);
      if (h < 0) topFacedBoxes(os, terrain, "ramp_end", x3, 0, x3 + L, 0, w, -h + 1, piece);
      break;
    }
    case TerrainType::Platform: {
      const double drop = sc.params.get("platform.ground_drop_m");
      os << "    <geom name=\"ground\" type=\"plane\" class=\"terrain\" pos=\"0 0 " << -drop << "\" size=\"" << L
         << " " << L << " 1\"/>\n";
      // Stands under the rear frame and the front frame: visual only, the weld holds the machine.
      os << "    <geom name=\"stand_rear\" type=\"box\" pos=\"0 0 " << (0.3 - drop) / 2 << "\" size=\"0.5 0.8 "
         << (0.3 + drop) / 2 << "\" rgba=\"0.3 0.3 0.35 1\" contype=\"0\" conaffinity=\"0\"/>\n";
      break;
    }
  }
  int k = 0;
  for (const Obstacle& o : sc.terrain.obstacles) {
    const double z = terrainHeight(sc.terrain, o.x_m);
    terrain.push_back("obstacle_" + std::to_string(k++));
    os << "    <geom name=\"" << terrain.back() << "\" type=\"box\" class=\"terrain\" rgba=\"0.5 0.5 0.5 1\" pos=\""
       << o.x_m << " " << o.y_m << " " << z + o.height_m / 2 << "\" size=\"" << o.length_m / 2 << " "
       << o.width_m / 2 << " " << o.height_m / 2 << "\" euler=\"0 " << -terrainPitch(sc.terrain, o.x_m) << " 0\"/>\n";
  }
  os << "  </worldbody>\n";
  if (!visual) {
    // Parameters are filled in after compiling (setPairsFromGeoms), from the geoms themselves.
    os << "  <contact>\n";
    for (const std::string& g : terrain)
      for (const char* tyre : kTyreGeoms) os << "    <pair geom1=\"" << g << "\" geom2=\"" << tyre << "\"/>\n";
    os << "  </contact>\n";
  }
  if (sc.terrain.type == TerrainType::Platform)
    os << "  <equality><weld name=\"platform\" body1=\"rear_frame\"/></equality>\n";
  os << "</mujoco>\n";
  return os.str();
}

// The name the scene includes the machine by; both files are in a MuJoCo virtual file system.
constexpr const char* kMachineVfsName = "grader.xml";
constexpr const char* kSceneVfsName = "scene.xml";

// Compiles `scene` with `machine` as the file it includes; null and MuJoCo's message on failure.
mjModel* loadFromMemory(const std::string& scene, const std::string& machine, std::string* error) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  for (const auto& [name, text] : {std::pair{kSceneVfsName, &scene}, std::pair{kMachineVfsName, &machine}}) {
    if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(text->size())) != 0) {
      mj_deleteVFS(&vfs);
      *error = "cannot build the scene in memory";
      return nullptr;
    }
    std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, name)], text->data(), text->size());
  }
  char err[1024] = "";
  mjModel* m = mj_loadXML(kSceneVfsName, &vfs, err, sizeof(err));
  mj_deleteVFS(&vfs);
  *error = err;
  for (char& c : *error)
    if (c == '\n') c = ' ';
  return m;
}

}  // namespace

std::string buildSceneXml(const Scenario& sc, const std::string& modelsDir) {
  // Self-contained: the machine's elements in place of the include. MuJoCo 2.2.2 puts the including
  // file's folder in front of even an absolute include path, so an include opens only from the
  // folder it names; the inlined scene opens anywhere, on any machine.
  const std::string machinePath = modelsDir + "/grader.xml";
  const std::string machine = machineXml(machinePath, MachineModel::Visual);
  std::size_t root = machine.find("\n<mujoco");
  root = root == std::string::npos ? machine.find("<mujoco") : root + 1;
  const std::size_t open = machine.find('>', root), close = machine.rfind("</mujoco>");
  if (root == std::string::npos || open == std::string::npos || close == std::string::npos || close < open)
    throw InputError(machinePath, 0, "not an MJCF file (expected a <mujoco> root)");
  std::string scene = sceneXml(sc, machinePath, MachineModel::Visual);
  const std::string include = "  <include file=\"" + machinePath + "\"/>\n";
  scene.replace(scene.find(include), include.size(),
                "  <!-- the machine, " + machinePath + ", inlined -->" + machine.substr(open + 1, close - open - 1));
  return scene;
}

void setPairsFromGeoms(mjModel* m) {
  for (int i = 0; i < m->npair; ++i) {
    const int g1 = m->pair_geom1[i], g2 = m->pair_geom2[i];
    // MuJoCo's rule for geoms of different priority: the higher one's parameters. Equal
    // priorities would mix (solmix); grader.xml gives the tyres priority 1 so that they never do.
    if (m->geom_priority[g1] == m->geom_priority[g2])
      throw std::logic_error("contact pair of geoms with equal priority: their mix is not reproduced");
    const int g = m->geom_priority[g1] > m->geom_priority[g2] ? g1 : g2;
    m->pair_dim[i] = m->geom_condim[g];
    std::memcpy(m->pair_solref + mjNREF * i, m->geom_solref + mjNREF * g, sizeof(mjtNum) * mjNREF);
    std::memcpy(m->pair_solimp + mjNIMP * i, m->geom_solimp + mjNIMP * g, sizeof(mjtNum) * mjNIMP);
    // Sliding, torsional and rolling friction, each used for both of its directions.
    const mjtNum* f = m->geom_friction + 3 * g;
    const mjtNum pairFriction[5] = {f[0], f[0], f[1], f[2], f[2]};
    std::memcpy(m->pair_friction + 5 * i, pairFriction, sizeof pairFriction);
    m->pair_margin[i] = std::max(m->geom_margin[g1], m->geom_margin[g2]);
    m->pair_gap[i] = std::max(m->geom_gap[g1], m->geom_gap[g2]);
  }
}

mjModel* compileScene(const Scenario& sc, const std::string& modelsDir, MachineModel which) {
  const std::string machineFile = modelsDir + "/grader.xml";
  std::string err;
  mjModel* m = loadFromMemory(sceneXml(sc, kMachineVfsName, which), machineXml(machineFile, which), &err);
  if (m) {
    setPairsFromGeoms(m);
    return m;
  }
  if (which == MachineModel::Physics) {
    // MuJoCo's message names lines of the filtered copy: the file as written gives its own lines.
    std::string fullErr;
    if (mjModel* full = loadFromMemory(sceneXml(sc, kMachineVfsName, MachineModel::Visual),
                                       machineXml(machineFile, MachineModel::Visual), &fullErr)) {
      mj_deleteModel(full);
      err += " (in the physics model, without the drawn-only geoms)";
    } else {
      err = fullErr;
    }
  }
  throw InputError(machineFile, 0, "MuJoCo rejected the scene (" + err + ")");
}

}  // namespace gs
