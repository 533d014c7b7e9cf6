#include "render/camera.h"

#include <cmath>
#include <vector>

#include "core/suggest.h"
#include "core/units.h"
#include "render/flag_error.h"
#include "render/video_settings.h"

namespace gs::render {

namespace {

constexpr double kDeg = kPi / 180.0;
// Time constants of the follow filters [s]: long enough to take out the tandem bounce and the
// steering jitter, short enough that a turn stays framed.
constexpr double kHeadingTau = 0.8, kPitchTau = 0.8, kHeightTau = 0.3;

// First-order low-pass step; exact for any dt (no overshoot at low frame rates).
double follow(double state, double target, double dt, double tau) {
  return target + (state - target) * std::exp(-dt / tau);
}

double wrapPi(double a) { return std::remainder(a, 2 * kPi); }

}  // namespace

CameraRig::CameraRig(const mjModel* m, const std::string& mode) : ids_(m) {
  if (mode == "chase") mode_ = Mode::Chase;
  else if (mode == "chase_level") mode_ = Mode::ChaseLevel;
  else if (mode == "front") mode_ = Mode::Front;
  else if (mode == "side") mode_ = Mode::Side;
  else if (mode == "top") mode_ = Mode::Top;
  else if (mode == "wheel") mode_ = Mode::Wheel;
  else {
    mode_ = Mode::Fixed;
    fixedId_ = mj_name2id(m, mjOBJ_CAMERA, mode.c_str());
    if (fixedId_ < 0) {
      std::string names;
      std::vector<std::string> all = {"chase", "chase_level", "front", "side", "top", "wheel"};
      for (int i = 0; i < m->ncam; ++i) {
        names += std::string(", ") + mj_id2name(m, mjOBJ_CAMERA, i);
        all.push_back(mj_id2name(m, mjOBJ_CAMERA, i));
      }
      throw FlagError("--camera", "unknown camera (got " + mode + ", expected chase, chase_level, front, side, top, wheel" +
                                      names + didYouMean(mode, all) + ")");
    }
  }
}

void CameraRig::update(const mjModel* m, const mjData* d, double dt, mjvCamera* cam) {
  if (mode_ == Mode::Fixed) {
    cam->type = mjCAMERA_FIXED;
    cam->fixedcamid = fixedId_;
    return;
  }
  const MachinePose p = machinePose(ids_, d);
  if (!started_ || dt <= 0) {
    heading_ = p.heading;
    pitch_ = p.pitch;
    lookZ_ = p.centre[2];
    started_ = true;
  } else {
    // Follow the heading along the short way round, so a heading crossing +-180 deg does not spin.
    heading_ = heading_ + (1 - std::exp(-dt / kHeadingTau)) * wrapPi(p.heading - heading_);
    pitch_ = follow(pitch_, p.pitch, dt, kPitchTau);
    lookZ_ = follow(lookZ_, p.centre[2], dt, kHeightTau);
  }
  cam->type = mjCAMERA_FREE;
  cam->lookat[0] = p.centre[0];  // horizontal motion is smooth already: no lag
  cam->lookat[1] = p.centre[1];
  cam->lookat[2] = lookZ_ + 0.9;
  double az = 0, elev = 0, dist = 0;  // MuJoCo: azimuth = view direction about +z, elevation < 0 looks down
  switch (mode_) {
    case Mode::Chase:
    case Mode::ChaseLevel: az = heading_ + 40 * kDeg, elev = -15 * kDeg, dist = 14; break;
    case Mode::Front: az = heading_ + (180 + 35) * kDeg, elev = -16 * kDeg, dist = 11.5; break;
    case Mode::Side: az = heading_ + 90 * kDeg, elev = -6 * kDeg, dist = 13; break;
    case Mode::Top: az = 90 * kDeg, elev = -89.5 * kDeg, dist = 16; break;
    case Mode::Wheel:
      az = heading_ - 125 * kDeg, elev = -10 * kDeg, dist = 4.8;
      for (int i = 0; i < 3; ++i) cam->lookat[i] = d->xpos[3 * ids_.wheel[0] + i];
      break;
    case Mode::Fixed: break;
  }
  if (mode_ == Mode::ChaseLevel) {
    // The horizon stays level; only where the ground behind rises above the line of sight (going
    // down a grade steeper than the 15 deg view) does the camera climb, so it never looks from
    // inside the slope.
    const double slope = std::atan(std::tan(pitch_) * std::cos(az - heading_));
    elev = std::min(elev, slope - 8 * kDeg);
  } else if (mode_ != Mode::Top) {
    // Keep the same angle to the ground on a slope: tilt by the terrain's slope along the view
    // (the machine pitch projected on the view direction), so downhill the camera rises with the
    // ground behind it instead of sinking into it, and uphill it does not look into the slope.
    elev += std::atan(std::tan(pitch_) * std::cos(az - heading_));
  }
  (void)m;
  cam->azimuth = az / kDeg;
  cam->elevation = elev / kDeg;
  cam->distance = dist;
}

}  // namespace gs::render
