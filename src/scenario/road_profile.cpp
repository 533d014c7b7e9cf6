#include "scenario/road_profile.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.h"

namespace gs {

namespace {
std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
}  // namespace

RoadProfile::RoadProfile(std::vector<ProfilePoint> points, double R, double maxGradePct, const std::string& file)
    : pts_(std::move(points)) {
  if (pts_.size() < 2)
    throw InputError(file, pts_.empty() ? 0 : pts_.front().line,
                     "a terrain profile needs at least two <point>s (got " + std::to_string(pts_.size()) + ")");
  const std::size_t n = pts_.size();
  std::vector<double> g(n + 1, 0.0);  // g[k]: grade before point k (g[0] and g[n]: level ends)
  for (std::size_t k = 1; k < n; ++k) {
    const ProfilePoint &a = pts_[k - 1], &b = pts_[k];
    if (!(b.x_m > a.x_m))
      throw InputError(file, b.line, "profile points must have increasing x_m (got " + num(b.x_m) + " after " +
                                         num(a.x_m) + " at line " + std::to_string(a.line) + ")");
    g[k] = (b.z_m - a.z_m) / (b.x_m - a.x_m);
    if (std::fabs(g[k]) * 100 > maxGradePct)
      throw InputError(file, b.line, "profile grade from x_m=" + num(a.x_m) + " to " + num(b.x_m) + " is " +
                                         num(g[k] * 100) + " % (the terrain supports at most " + num(maxGradePct) + " %)");
  }
  for (std::size_t k = 0; k < n; ++k)
    // A parabolic vertical curve: z'' = (g_out - g_in) / L = +-1/R, so L = R |g_out - g_in|.
    curves_.push_back({pts_[k].x_m, 0.5 * R * std::fabs(g[k + 1] - g[k]), g[k], g[k + 1]});
  for (std::size_t k = 1; k < n; ++k) {
    const Curve &a = curves_[k - 1], &b = curves_[k];
    if (a.half_m + b.half_m > b.x_m - a.x_m)
      throw InputError(file, pts_[k].line, "profile points at x_m=" + num(a.x_m) + " and " + num(b.x_m) +
                                               " are too close for their vertical curves (need " +
                                               num(a.half_m + b.half_m) + " m at terrain.vertical_curve_radius_m=" +
                                               num(R) + ")");
  }
}

double RoadProfile::height(double x) const {
  // The curve whose span holds x, else the straight grade between the points either side.
  auto it = std::upper_bound(curves_.begin(), curves_.end(), x, [](double v, const Curve& c) { return v < c.x_m; });
  const std::size_t k = static_cast<std::size_t>(it - curves_.begin());  // first point beyond x
  for (std::size_t j : {k, k - 1}) {
    if (j >= curves_.size()) continue;
    const Curve& c = curves_[j];
    const double xa = c.x_m - c.half_m;
    if (c.half_m > 0 && x >= xa && x <= c.x_m + c.half_m) {
      const double za = pts_[j].z_m - c.g_in * c.half_m, u = x - xa;
      return za + c.g_in * u + (c.g_out - c.g_in) / (4 * c.half_m) * u * u;
    }
  }
  if (k == 0) return pts_.front().z_m;
  if (k == pts_.size()) return pts_.back().z_m;
  const ProfilePoint& a = pts_[k - 1];
  return a.z_m + curves_[k - 1].g_out * (x - a.x_m);
}

double RoadProfile::grade(double x) const {
  for (const Curve& c : curves_)
    if (c.half_m > 0 && x >= c.x_m - c.half_m && x <= c.x_m + c.half_m)
      return c.g_in + (c.g_out - c.g_in) * (x - (c.x_m - c.half_m)) / (2 * c.half_m);
  if (x <= pts_.front().x_m || x >= pts_.back().x_m) return 0.0;
  auto it = std::upper_bound(curves_.begin(), curves_.end(), x, [](double v, const Curve& c) { return v < c.x_m; });
  return std::prev(it)->g_out;
}

double RoadProfile::crossSlope(double x) const {
  if (x <= pts_.front().x_m) return pts_.front().cross_slope_percent / 100;
  if (x >= pts_.back().x_m) return pts_.back().cross_slope_percent / 100;
  auto it = std::upper_bound(pts_.begin(), pts_.end(), x, [](double v, const ProfilePoint& p) { return v < p.x_m; });
  const ProfilePoint &b = *it, &a = *std::prev(it);
  return (a.cross_slope_percent + (b.cross_slope_percent - a.cross_slope_percent) * (x - a.x_m) / (b.x_m - a.x_m)) / 100;
}

}  // namespace gs
