#pragma once
// Tyre-ground force model: physical tread deflection (spring c + damper d between rim and a
// contact patch that slides on the ground with the steady friction curve) on top of a normal-only
// contact. Pure C++17, no MuJoCo. Equations and parameter sources: src/tyre/README.md.
//
// Contact frame (chosen by the host): n = contact normal, e_x = normalize(axle x n) signed so
// that positive spin rolls forward, e_y = n x e_x. Every vector below is in (e_x, e_y).
#include <string>
#include <vector>

namespace gs {

class ParamSet;

// One ground surface (models/params/surfaces.xml, names surface.<name>.*).
struct SurfaceParams {
  double mu = 0;                  // peak traction coefficient mu_peak [-]
  double rolling_resistance = 0;  // c_rr [-]: rolling moment = c_rr * N * R
  double slip_peak = 0;           // practical slip at which mu_peak is reached [-], (0, 1)
  double slide_ratio = 0;         // mu_slide / mu_peak at full slide (slip 1) [-], (0, 1]

  // Reads surface.<name>.{mu,rolling_resistance,slip_peak,slide_ratio}; throws
  // std::out_of_range naming the known surfaces if <name> is not declared.
  static SurfaceParams from(const ParamSet& ps, const std::string& name);
  // A surface given by numbers (scenario friction= rolling_resistance=; the host takes slip_peak
  // and slide_ratio from its own defaults, e.g. terrain.custom_*). Validated.
  static SurfaceParams custom(double mu, double rolling_resistance, double slip_peak,
                              double slide_ratio);
  // Every surface name declared in ps (those with a surface.<name>.mu), sorted.
  static std::vector<std::string> names(const ParamSet& ps);
  // Throws std::invalid_argument if a value is outside its physical range.
  void validate() const;
};

struct TyreParams {
  double rolling_radius_m = 0;                 // R
  double tread_stiffness_N_per_m = 0;          // c: longitudinal = lateral stiffness of the
                                               //   tyre between rim and contact patch
  double initial_slope_ratio = 0;              // a = (dmu/ds at 0) * slip_peak / mu_peak
  double low_speed_damping_Ns_per_m = 0;       // d: tread damping on the deflection rate
  double static_slide_speed_mps = 0;           // v_st: below it the falling branch of the
                                               //   patch friction fades out (T7)
  double rolling_resistance_smoothing_mps = 0; // v_rr: tanh(omega R / v_rr) smoothing

  static TyreParams from(const ParamSet& ps);  // tyre.* parameters
  void validate() const;                       // throws std::invalid_argument
};

struct TyreInput {
  double normal_force_N = 0;   // N >= 0 (from the previous step); N <= 0: wheel airborne
  double v_slip_x_mps = 0;     // sliding velocity of the tyre material at the contact,
  double v_slip_y_mps = 0;     //   contact frame (for a rigid wheel: v_contact_point)
  double v_hub_x_mps = 0;      // hub forward speed (along e_x)
  double omega_R_mps = 0;      // wheel spin (about the axle, positive = forward) x rolling radius
  double dt_s = 0;             // step, > 0
};

struct TyreOutput {
  double force_x_N = 0, force_y_N = 0;  // ground force on the tyre, contact frame
  double rolling_moment_Nm = 0;  // about the axle, same sign convention as spin; opposes it
  double slip_x = 0, slip_y = 0;  // steady-state practical slip -V_s/v_ref, in [-1, 1]
                                  // (0 when v_ref = 0); driving slip positive
  double transient_slip_x = 0, transient_slip_y = 0;  // patch slip -w/v_ref (T10), |.| <= 1;
                                  // = practical slip in steady state; at v_ref = 0: 0 stuck,
                                  // unit direction when sliding
};

// Physical tread deflection x_e [m] (T6), |x_e| <= mu_p N / c; kept explicit so a host can store it per mjData (copy/reset safe).
struct TyreState {
  double u_x_m = 0, u_y_m = 0;
};

class TyreModel {
 public:
  TyreModel(const TyreParams& tyre, const SurfaceParams& surface);
  void setSurface(const SurfaceParams& surface);  // keeps the deflection (clamped to the limit)
  // Advances the deflection by dt and returns the forces for this step. Throws
  // std::invalid_argument on a non-finite input or dt <= 0.
  TyreOutput step(const TyreInput& in);
  void reset() { state_ = TyreState{}; }
  const TyreState& state() const { return state_; }
  void setState(const TyreState& s) { state_ = s; }
  const TyreParams& tyre() const { return tyre_; }
  const SurfaceParams& surface() const { return surface_; }
  // The deflection and the surface under the tyre (a split-mu track changes it) (core/archive.h).
  template <class Ar>
  void visit(Ar& ar) {
    ar(surface_.mu, surface_.rolling_resistance, surface_.slip_peak, surface_.slide_ratio, state_.u_x_m, state_.u_y_m);
  }

 private:
  TyreParams tyre_;
  SurfaceParams surface_;
  TyreState state_;
};

// The steady traction curve mu(s) (signed: odd in s), |s| is practical slip; for |s| >= 1 it is
// +-mu_slide. Peak exactly mu_peak at |s| = slip_peak.
double steadyTraction(const TyreParams& tyre, const SurfaceParams& surface, double slip);

// Standstill spring stiffness K [N/m] (for stability checks): the tread stiffness c (T6), the
// same on every surface and at every load (arguments kept for the callers' sake).
double standstillStiffness(const TyreParams& tyre, const SurfaceParams& surface,
                           double normal_force_N);

// Small-slip relaxation length sigma = N k0 / c [m] (T12): the rolling distance over which the
// force builds up in the adhesive range; shorter on soft, low-slope surfaces.
double relaxationLength(const TyreParams& tyre, const SurfaceParams& surface,
                        double normal_force_N);

}  // namespace gs
