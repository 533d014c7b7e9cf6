#pragma once
// A road profile along x: the (x, z) points of a scenario's <terrain type="profile"> (or of a
// ramp), each kink between two grades replaced by a parabolic vertical curve of curvature
// 1/radius (road design practice: AASHTO's vertical curves), so the surface and its grade are
// continuous. Before the first point and after the last the road is level at their heights.
// Pure geometry, no MuJoCo: the scene samples it into a height field (scene_builder.cpp), the
// placement and tests read heights and grades from it.
#include <string>
#include <vector>

namespace gs {

// Steepest grade and cross-slope a terrain takes [%]: 100 % (45 deg) is far past any grader's
// traction or tipping limit; steeper is almost surely a typo (terrain.grade_percent's range too).
constexpr double kMaxGradePercent = 100;

struct ProfilePoint {
  double x_m = 0, z_m = 0;
  double cross_slope_percent = 0;  // rise toward +y (the machine's left at heading 0) per 100 m
  int line = 0;                    // scenario line, for messages
};

class RoadProfile {
 public:
  // Throws InputError(file, point line) for fewer than two points, x not strictly increasing,
  // a grade beyond +-max_grade_percent, or two vertical curves that overlap (points too close
  // for the radius).
  RoadProfile(std::vector<ProfilePoint> points, double curve_radius_m, double max_grade_percent,
              const std::string& file);
  double height(double x_m) const;
  double grade(double x_m) const;  // dz/dx
  double crossSlope(double x_m) const;  // dz/dy, linear between points, held beyond the ends
  double firstX() const { return pts_.front().x_m; }
  double lastX() const { return pts_.back().x_m; }
  // The x span of the vertical curves (a curve's x range is [x - half, x + half]).
  struct Curve { double x_m, half_m, g_in, g_out; };
  const std::vector<Curve>& curves() const { return curves_; }

 private:
  std::vector<ProfilePoint> pts_;
  std::vector<Curve> curves_;  // one per point (half_m = 0 where the grade does not change)
};

}  // namespace gs
