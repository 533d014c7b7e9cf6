#include "sim/scene_builder.h"

#include <cmath>
#include <cstring>
#include <sstream>

#include "core/input_error.h"
#include "sim/drive_registry.h"

namespace gs {

namespace {

double gradeAngle(const TerrainSpec& t) { return std::atan(t.grade_percent / 100.0); }

// Boxes whose top faces run from (x0, z0) to (x1, z1) in the x-z plane, `halfWidth` wide in y,
// reaching `depth` below the lower end. Split into pieces of at most `piece` metres: MuJoCo's
// general convex collision (cylinder-box) loses precision on boxes far larger than the wheel.
void topFacedBoxes(std::ostringstream& os, const std::string& name, double x0, double z0, double x1,
                   double z1, double halfWidth, double depth, double piece) {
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
    os << "    <geom name=\"" << name << "_" << k << "\" type=\"box\" class=\"terrain\" pos=\"" << cx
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

std::string buildSceneXml(const Scenario& sc, const std::string& modelsDir) {
  const double L = sc.params.get("terrain.ground_size_m");
  std::ostringstream os;
  os.precision(10);
  os << "<mujoco model=\"" << sc.name << "\">\n"
     << "  <include file=\"" << modelsDir << "/grader.xml\"/>\n"
     << "  <option timestep=\"" << sc.timestep_s << "\"/>\n"
     << "  <size nuserdata=\"" << frontDriveStateSize(sc.hydraulics) << "\"/>\n"
     << "  <visual><headlight ambient=\"0.3 0.3 0.3\" diffuse=\"0.5 0.5 0.5\"/><quality shadowsize=\"4096\"/></visual>\n"
     << "  <asset>\n"
     << "    <texture name=\"scene_sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.55 0.7 0.9\" rgb2=\"0.95 0.95 1\" width=\"512\" height=\"512\"/>\n"
     << "    <texture name=\"scene_ground\" type=\"2d\" builtin=\"checker\" rgb1=\"0.62 0.52 0.38\" rgb2=\"0.55 0.46 0.33\" mark=\"edge\" markrgb=\"0.4 0.33 0.24\" width=\"512\" height=\"512\"/>\n"
     << "    <material name=\"scene_ground\" texture=\"scene_ground\" texrepeat=\"0.5 0.5\" texuniform=\"true\" reflectance=\"0\"/>\n"
     << "  </asset>\n"
     << "  <default><default class=\"terrain\"><geom material=\"scene_ground\" contype=\"1\" conaffinity=\"1\" condim=\"1\"/></default></default>\n"
     << "  <worldbody>\n"
     << "    <light name=\"sun\" directional=\"true\" pos=\"0 0 50\" dir=\"-0.3 0.2 -1\" castshadow=\"true\" diffuse=\"0.7 0.7 0.7\"/>\n";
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
      if (h < 0) topFacedBoxes(os, "ramp_start", -L, 0, x0, 0, w, -h + 1, piece);
      topFacedBoxes(os, "ramp_up", x0, 0, x1, h, w, 1, piece);
      topFacedBoxes(os, "ramp_top", x1, h, x2, h, w, h > 0 ? h + 1 : 1, piece);
      topFacedBoxes(os, "ramp_down", x2, h, x3, 0, w, 1, piece);
      if (h < 0) topFacedBoxes(os, "ramp_end", x3, 0, x3 + L, 0, w, -h + 1, piece);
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
    os << "    <geom name=\"obstacle_" << k++ << "\" type=\"box\" class=\"terrain\" rgba=\"0.5 0.5 0.5 1\" pos=\""
       << o.x_m << " " << o.y_m << " " << z + o.height_m / 2 << "\" size=\"" << o.length_m / 2 << " "
       << o.width_m / 2 << " " << o.height_m / 2 << "\" euler=\"0 " << -terrainPitch(sc.terrain, o.x_m) << " 0\"/>\n";
  }
  os << "  </worldbody>\n";
  if (sc.terrain.type == TerrainType::Platform)
    os << "  <equality><weld name=\"platform\" body1=\"rear_frame\"/></equality>\n";
  os << "</mujoco>\n";
  return os.str();
}

mjModel* compileScene(const Scenario& sc, const std::string& modelsDir) {
  const std::string xml = buildSceneXml(sc, modelsDir);
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "scene.xml";
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size())) != 0)
    throw InputError(sc.file, 0, "cannot build the scene in memory");
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, name)], xml.data(), xml.size());
  char err[1024] = "";
  mjModel* m = mj_loadXML(name, &vfs, err, sizeof(err));
  mj_deleteVFS(&vfs);
  if (!m) {
    std::string e = err;
    for (char& c : e)
      if (c == '\n') c = ' ';
    throw InputError(modelsDir + "/grader.xml", 0, "MuJoCo rejected the scene (" + e + ")");
  }
  return m;
}

}  // namespace gs
