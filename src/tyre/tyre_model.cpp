// Tyre-ground force model; equation numbers (T1)...(T12) refer to src/tyre/README.md.
#include "tyre/tyre_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/params.h"

namespace gs {

namespace {

// Full slide: practical slip 1 by definition (locked wheel, or a wheel spinning in place). The
// curve ends there (mu_slide beyond). Not a tunable: the slip definition fixes it.
constexpr double kFullSlide = 1.0;

const char* const kSurfacePrefix = "surface.";
const char* const kMuSuffix = ".mu";

double smoothstep01(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// A literal, not a std::string: step() checks its input on every call, and building the message
// when nothing is wrong cost two heap allocations per tyre per step.
void require(bool ok, const char* what) {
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
  require(std::isfinite(tread_stiffness_N_per_m) && tread_stiffness_N_per_m > 0.0,
          "tyre tread stiffness must be > 0");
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
  t.tread_stiffness_N_per_m = ps.get("tyre.tread_stiffness_N_per_m");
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

double standstillStiffness(const TyreParams& t, const SurfaceParams&, double) {
  return t.tread_stiffness_N_per_m;  // (T6) a tyre property: the same on every surface and load
}

double relaxationLength(const TyreParams& t, const SurfaceParams& s, double normal_force_N) {
  return normal_force_N * t.initial_slope_ratio * s.mu / s.slip_peak / t.tread_stiffness_N_per_m;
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
  // (T5) reference speed: no positive floor, so at standstill the deflection is a spring.
  const double v_ref = std::max(std::fabs(in.v_hub_x_mps), std::fabs(in.omega_R_mps));
  if (v_ref > 0.0) {
    out.slip_x = std::clamp(-in.v_slip_x_mps / v_ref, -kFullSlide, kFullSlide);
    out.slip_y = std::clamp(-in.v_slip_y_mps / v_ref, -kFullSlide, kFullSlide);
  }
  if (N <= 0.0) {  // airborne: the tread relaxes at once, no force
    state_ = TyreState{};
    return out;
  }

  const double dt = in.dt_s;
  const double mu_peak = surface_.mu;
  const double mu_slide = surface_.slide_ratio * mu_peak;  // (T1)
  const double c = tyre_.tread_stiffness_N_per_m;  // (T6) tread stiffness
  const double d = tyre_.low_speed_damping_Ns_per_m;         // (T6) tread damping
  const double D = c * dt + d;  // (T8) implicit spring + damper seen by the patch velocity
  // (T7) Stribeck-type fade of the falling branch: full below v_st -> none (mu stays mu_peak past
  // the peak), so a wheel at rest never sees a friction that falls with sliding.
  const double v_b = std::max(v_ref, std::hypot(in.v_slip_x_mps, in.v_slip_y_mps));
  const double phi = smoothstep01(v_b / tyre_.static_slide_speed_mps);
  const double sp = surface_.slip_peak;
  // g(w): friction force of the patch sliding at speed w >= 0 (T9), patch slip w / v_ref.
  // v_ref > 0 here (the v_ref = 0 case is handled without g).
  auto g = [&](double w) {
    const double s = w / v_ref;
    if (s <= sp) return N * s * muOverSlip(tyre_, surface_, s);
    const double fall = s < kFullSlide ? smoothstep01((s - sp) / (kFullSlide - sp)) : 1.0;
    return N * (mu_peak - (mu_peak - mu_slide) * phi * fall);
  };
  // (T8) trial force with the patch stuck (w = 0).
  const double ftx = c * state_.u_x_m - D * in.v_slip_x_mps;
  const double fty = c * state_.u_y_m - D * in.v_slip_y_mps;
  const double ft = std::hypot(ftx, fty);
  // Patch sliding speed w: smallest root of h(w) = D w + g(w) = |F_tr| (T10).
  double w = 0.0;
  if (ft > 0.0) {
    if (v_ref <= 0.0) {  // static friction mu_peak, sliding friction mu_peak - (..) phi
      if (ft > mu_peak * N) {
        const double mu_se = mu_peak - (mu_peak - mu_slide) * phi;
        w = std::max(0.0, (ft - mu_se * N) / D);
      }
    } else {
      auto h = [&](double x) { return D * x + g(x) - ft; };
      // Root in a bracket h(lo) < 0 <= h(hi): Illinois regula falsi (superlinear, never leaves
      // the bracket; a few iterations where plain bisection took ~50 in the hot path). 1e-12 of
      // the bracket is far below any force resolution that matters (N * 1e-12).
      auto bisect = [&](double lo, double hi) {
        double hlo = h(lo), hhi = h(hi);
        int side = 0;
        for (int i = 0; i < 100 && hi - lo > 1e-12 * hi; ++i) {
          const double x = (hhi - hlo) > 0.0 ? hi - hhi * (hi - lo) / (hhi - hlo) : 0.5 * (lo + hi);
          const double hx = h(x);
          if (hx < 0.0) {
            lo = x, hlo = hx;
            if (side == -1) hhi *= 0.5;
            side = -1;
          } else {
            hi = x, hhi = hx;
            if (side == 1) hlo *= 0.5;
            side = 1;
          }
          if (hx == 0.0) return x;
        }
        return 0.5 * (lo + hi);
      };
      const double w_p = sp * v_ref;
      if (h(w_p) >= 0.0) {
        w = bisect(0.0, w_p);  // rising branch: h strictly increasing, unique
      } else {
        constexpr int kScan = 16;  // falling branch: first sign change
        double lo = w_p;
        bool found = false;
        for (int k = 1; k <= kScan && !found; ++k) {
          const double hi = w_p + (v_ref - w_p) * k / kScan;
          if (h(hi) >= 0.0) {
            w = bisect(lo, hi);
            found = true;
          }
          lo = hi;
        }
        if (!found) w = (ft - N * (mu_peak - (mu_peak - mu_slide) * phi)) / D;  // beyond s = 1
      }
    }
  }
  // Patch velocity opposite to the trial force; force F = F_tr + D w_vec = F_hat g(w).
  const double ex = ft > 0.0 ? ftx / ft : 0.0, ey = ft > 0.0 ? fty / ft : 0.0;
  const double wx = -w * ex, wy = -w * ey;
  const double fx = ftx + D * wx, fy = fty + D * wy;
  // (T6) deflection rate = patch velocity - rim velocity; backward Euler.
  state_.u_x_m += dt * (wx - in.v_slip_x_mps);
  state_.u_y_m += dt * (wy - in.v_slip_y_mps);

  out.force_x_N = fx;
  out.force_y_N = fy;
  if (v_ref > 0.0) {
    out.transient_slip_x = std::clamp(-wx / v_ref, -kFullSlide, kFullSlide);
    out.transient_slip_y = std::clamp(-wy / v_ref, -kFullSlide, kFullSlide);
  } else if (w > 0.0) {
    out.transient_slip_x = -wx / w;
    out.transient_slip_y = -wy / w;
  }

  // (T11) rolling-resistance moment, opposing spin, smoothed through zero spin.
  out.rolling_moment_Nm = -surface_.rolling_resistance * N * tyre_.rolling_radius_m *
                          std::tanh(in.omega_R_mps / tyre_.rolling_resistance_smoothing_mps);
  return out;
}

}  // namespace gs
