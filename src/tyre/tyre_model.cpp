// Tyre-ground force model; equation numbers (T1)...(T9) refer to src/tyre/README.md.
#include "tyre/tyre_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/params.h"

namespace gs {

namespace {

// Full slide: practical slip 1 by definition (locked wheel, or a wheel spinning in place). The
// curve ends there and the deflection is clamped to sigma * kFullSlide. Not a tunable: the slip
// definition fixes it.
constexpr double kFullSlide = 1.0;

const char* const kSurfacePrefix = "surface.";
const char* const kMuSuffix = ".mu";

double smoothstep01(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// mu(s) / s for s >= 0 (finite at s = 0): lets the force be N * (mu/s) * s_vec without a
// division by |s| (eq. T4 with T3).
double muOverSlip(const TyreParams& t, const SurfaceParams& s, double slip) {
  const double mu_peak = s.mu;
  const double sp = s.slip_peak;
  if (slip <= sp) {
    const double a = t.initial_slope_ratio;
    const double k0 = a * mu_peak / sp;  // dmu/ds at 0 (T2)
    const double x = slip / sp;
    return k0 / (1.0 + x * (x + a - 2.0));  // (T3a) / s
  }
  return steadyTraction(t, s, slip) / slip;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
void SurfaceParams::validate() const {
  require(std::isfinite(mu) && mu > 0.0, "surface mu must be > 0");
  require(std::isfinite(rolling_resistance) && rolling_resistance >= 0.0 &&
              rolling_resistance < 1.0,
          "surface rolling_resistance must be in [0, 1)");
  require(std::isfinite(slip_peak) && slip_peak > 0.0 && slip_peak < kFullSlide,
          "surface slip_peak must be in (0, 1)");
  require(std::isfinite(slide_ratio) && slide_ratio > 0.0 && slide_ratio <= 1.0,
          "surface slide_ratio must be in (0, 1]");
}

SurfaceParams SurfaceParams::from(const ParamSet& ps, const std::string& name) {
  const std::string p = kSurfacePrefix + name;
  if (!ps.has(p + kMuSuffix)) {
    std::string known;
    for (const auto& n : names(ps)) known += (known.empty() ? "" : ", ") + n;
    throw std::out_of_range("unknown surface \"" + name + "\" (expected one of: " + known + ")");
  }
  SurfaceParams s;
  s.mu = ps.get(p + kMuSuffix);
  s.rolling_resistance = ps.get(p + ".rolling_resistance");
  s.slip_peak = ps.get(p + ".slip_peak");
  s.slide_ratio = ps.get(p + ".slide_ratio");
  s.validate();
  return s;
}

SurfaceParams SurfaceParams::custom(double mu, double rolling_resistance, double slip_peak,
                                    double slide_ratio) {
  SurfaceParams s;
  s.mu = mu;
  s.rolling_resistance = rolling_resistance;
  s.slip_peak = slip_peak;
  s.slide_ratio = slide_ratio;
  s.validate();
  return s;
}

std::vector<std::string> SurfaceParams::names(const ParamSet& ps) {
  std::vector<std::string> out;
  const std::string pre = kSurfacePrefix, suf = kMuSuffix;
  for (const auto& kv : ps.all()) {
    const std::string& k = kv.first;
    if (k.size() > pre.size() + suf.size() && k.compare(0, pre.size(), pre) == 0 &&
        k.compare(k.size() - suf.size(), suf.size(), suf) == 0) {
      const std::string n = k.substr(pre.size(), k.size() - pre.size() - suf.size());
      if (n.find('.') == std::string::npos) out.push_back(n);
    }
  }
  return out;  // std::map order: already sorted
}

// ---------------------------------------------------------------------------------------------
void TyreParams::validate() const {
  require(std::isfinite(rolling_radius_m) && rolling_radius_m > 0.0, "tyre radius must be > 0");
  require(std::isfinite(relaxation_length_m) && relaxation_length_m > 0.0,
          "tyre relaxation length must be > 0");
  // a >= 2: no convex start (the curve is concave from s = 0); a <= 4 keeps it a curve that rises
  // over the whole [0, slip_peak] rather than a near-step.
  require(std::isfinite(initial_slope_ratio) && initial_slope_ratio >= 2.0 &&
              initial_slope_ratio <= 4.0,
          "tyre initial_slope_ratio must be in [2, 4]");
  require(std::isfinite(low_speed_damping_Ns_per_m) && low_speed_damping_Ns_per_m >= 0.0,
          "tyre low-speed damping must be >= 0");
  require(std::isfinite(static_slide_speed_mps) && static_slide_speed_mps > 0.0,
          "tyre static slide speed must be > 0");
  require(std::isfinite(rolling_resistance_smoothing_mps) && rolling_resistance_smoothing_mps > 0.0,
          "tyre rolling-resistance smoothing speed must be > 0");
}

TyreParams TyreParams::from(const ParamSet& ps) {
  TyreParams t;
  t.rolling_radius_m = ps.get("tyre.rolling_radius_m");
  t.relaxation_length_m = ps.get("tyre.relaxation_length_m");
  t.initial_slope_ratio = ps.get("tyre.initial_slope_ratio");
  t.low_speed_damping_Ns_per_m = ps.get("tyre.low_speed_damping_Ns_per_m");
  t.static_slide_speed_mps = ps.get("tyre.static_slide_speed_mps");
  t.rolling_resistance_smoothing_mps = ps.get("tyre.rolling_resistance_smoothing_mps");
  t.validate();
  return t;
}

// ---------------------------------------------------------------------------------------------
double steadyTraction(const TyreParams& t, const SurfaceParams& s, double slip) {
  const double sgn = slip < 0.0 ? -1.0 : 1.0;
  const double x = std::fabs(slip);
  const double mu_peak = s.mu;
  const double mu_slide = s.slide_ratio * s.mu;  // (T1)
  double mu;
  if (x <= s.slip_peak) {
    mu = x * muOverSlip(t, s, x);  // (T3a) rational rise, TMeasy
  } else if (x < kFullSlide) {
    const double w = smoothstep01((x - s.slip_peak) / (kFullSlide - s.slip_peak));
    mu = mu_peak - (mu_peak - mu_slide) * w;  // (T3b) cubic fall, zero slope at both ends
  } else {
    mu = mu_slide;  // (T3c)
  }
  return sgn * mu;
}

double standstillStiffness(const TyreParams& t, const SurfaceParams& s, double normal_force_N) {
  return normal_force_N * t.initial_slope_ratio * s.mu / (s.slip_peak * t.relaxation_length_m);
}

// ---------------------------------------------------------------------------------------------
TyreModel::TyreModel(const TyreParams& tyre, const SurfaceParams& surface)
    : tyre_(tyre), surface_(surface) {
  tyre_.validate();
  surface_.validate();
}

void TyreModel::setSurface(const SurfaceParams& surface) {
  surface.validate();
  surface_ = surface;
}

TyreOutput TyreModel::step(const TyreInput& in) {
  require(std::isfinite(in.normal_force_N) && std::isfinite(in.v_slip_x_mps) &&
              std::isfinite(in.v_slip_y_mps) && std::isfinite(in.v_hub_x_mps) &&
              std::isfinite(in.omega_R_mps) && std::isfinite(in.dt_s),
          "tyre input is not finite");
  require(in.dt_s > 0.0, "tyre time step must be > 0");

  TyreOutput out;
  const double N = in.normal_force_N;
  const double sigma = tyre_.relaxation_length_m;
  // (T5) reference speed: no positive floor, so at standstill u integrates like a spring.
  const double v_ref = std::max(std::fabs(in.v_hub_x_mps), std::fabs(in.omega_R_mps));
  if (v_ref > 0.0) {
    out.slip_x = std::clamp(-in.v_slip_x_mps / v_ref, -kFullSlide, kFullSlide);
    out.slip_y = std::clamp(-in.v_slip_y_mps / v_ref, -kFullSlide, kFullSlide);
  }
  if (N <= 0.0) {  // airborne: the tread relaxes at once, no force
    state_ = TyreState{};
    return out;
  }

  // (T6) backward Euler of du/dt = -V_s - (v_ref/sigma) u.
  const double dt = in.dt_s;
  const double den = 1.0 + dt * v_ref / sigma;
  double ux = (state_.u_x_m - dt * in.v_slip_x_mps) / den;
  double uy = (state_.u_y_m - dt * in.v_slip_y_mps) / den;
  // (T7) clamp |u| <= sigma * s_lim: the transient slip never passes full slide (force saturates
  // at mu_slide, u stays bounded), and near standstill (sliding and rolling speeds below v_st)
  // never passes slip_peak, so a wheel at rest is never on the falling branch: no negative
  // spring stiffness, hence no spring-back walk after a slide.
  const double v_b = std::max(v_ref, std::hypot(in.v_slip_x_mps, in.v_slip_y_mps));
  const double s_lim = surface_.slip_peak +
                       (kFullSlide - surface_.slip_peak) *
                           smoothstep01(v_b / tyre_.static_slide_speed_mps);
  const double u_max = sigma * s_lim;
  const double u_mag = std::hypot(ux, uy);
  const bool sliding = u_mag > u_max;
  if (sliding) {
    ux *= u_max / u_mag;
    uy *= u_max / u_mag;
  }
  const double du_x = (ux - state_.u_x_m) / dt;
  const double du_y = (uy - state_.u_y_m) / dt;
  state_.u_x_m = ux;
  state_.u_y_m = uy;

  // (T4) isotropic force from the transient slip s = u / sigma.
  const double sx = ux / sigma, sy = uy / sigma;
  const double g = N * muOverSlip(tyre_, surface_, std::hypot(sx, sy));  // N mu(|s|)/|s|
  double fx = g * sx, fy = g * sy;

  // (T8) damping on the deflection rate: -c V_s at standstill, zero in any steady state (so it
  // does not bend the steady curve and needs no fade with speed). It is the tread's damping in
  // the elastic (adhesion) regime: full up to slip_peak, faded out between slip_peak and
  // 2 slip_peak, off while the deflection is at its limit: where the patch slides, the force is
  // the sliding friction and damping would only hold it at mu_peak.
  const double s_mag = std::hypot(sx, sy);
  const double w_el = 1.0 - smoothstep01((s_mag - surface_.slip_peak) / surface_.slip_peak);
  if (!sliding) {
    fx += tyre_.low_speed_damping_Ns_per_m * w_el * du_x;
    fy += tyre_.low_speed_damping_Ns_per_m * w_el * du_y;
  }
  // Total never above the friction limit mu_peak * N.
  const double f_max = surface_.mu * N;
  const double f_mag = std::hypot(fx, fy);
  if (f_mag > f_max) {
    fx *= f_max / f_mag;
    fy *= f_max / f_mag;
  }
  out.force_x_N = fx;
  out.force_y_N = fy;
  out.transient_slip_x = sx;
  out.transient_slip_y = sy;

  // (T9) rolling-resistance moment, opposing spin, smoothed through zero spin.
  out.rolling_moment_Nm = -surface_.rolling_resistance * N * tyre_.rolling_radius_m *
                          std::tanh(in.omega_R_mps / tyre_.rolling_resistance_smoothing_mps);
  return out;
}

}  // namespace gs
