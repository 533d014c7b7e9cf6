#pragma once
// Hill start as an operator does it with the service brake and the inching pedal (schedule
// channel hill_start="1"; no MuJoCo). While it is on it overrides the schedule's brake and
// inching:
//   hold     brake 100 %; the inching pedal comes up from 100 % (clutch open) at
//            hill_start.inching_rate_pct_per_s, so the drive torque builds against the brakes.
//            The drive holds the machine once the service brakes no longer hold it back: their
//            summed torque on the tandem wheels has turned from resisting the rollback (> 0) to
//            resisting the drive (<= 0). Or the pedal is fully up (0 %): nothing more to give.
//   release  brake ramps to 0 over hill_start.brake_release_time_s; the pedal keeps coming up at
//            the same rate while the mean tandem slip stays below hill_start.spin_slip, and goes
//            back down at that rate while it is above (the operator feathers the pedal when the
//            wheels spin, instead of letting them slide the machine back down).
// The throttle stays the schedule's. The state restarts whenever hill_start is switched on.
namespace gs {

struct HillStartParams {
  double inching_rate_pct_per_s = 20;
  double brake_release_time_s = 0.5;
  double spin_slip = 0.12;
};

class HillStart {
 public:
  explicit HillStart(const HillStartParams& p) : p_(p) {}
  void reset();
  // rear_brake_torque_Nm: sum over the four tandem wheels of the previous step's brake torque
  // (+ = resisting backward rotation); rear_slip: their mean slip. Writes brake and inching.
  void apply(double rear_brake_torque_Nm, double rear_slip, double dt_s, double* brake_pct,
             double* inching_pct);
  bool released() const { return released_; }
  template <class Ar>
  void visit(Ar& ar) {  // the evolving state (core/archive.h)
    ar(released_, inching_, brake_);
  }

 private:
  HillStartParams p_;
  bool released_ = false;
  double inching_ = 100, brake_ = 100;
};

}  // namespace gs
