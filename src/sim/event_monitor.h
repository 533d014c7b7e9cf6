#pragma once
// The run monitor (docs/events.md): every run's events, what went wrong and when, computed from
// the simulator's ground truth each step (true tyre slips, wheel speeds, drive torques, flows,
// clutch states: Signals and FrontDriveSignals' truth block), never from the AWD controller's
// own view. It shares no code with the controller's skid detection. Thresholds: events.* in
// models/params/events.xml. Data flows one way: the monitor reads signals, nothing reads it back
// during the run.
#include <array>
#include <string>
#include <vector>

#include "core/params.h"
#include "sim/signals.h"

namespace gs {

enum class EventKind {
  AxleFight,            // power circulating between the driven axles
  DividerLock,          // the flow divider locked (tag: warranted / unwarranted)
  DividerUnlock,        // ... and unlocked (tag: warranted / unwarranted)
  ClutchClose,          // a hub clutch closing (tag: matched / opposite direction)
  ReliefFlow,           // flow over a cross-port relief (tag: stall / moving)
  Cavitation,           // the low side short of oil
  PressureAboveCutoff,  // line pressure above the drive's own pressure limit
  EngineLug,            // engine pulled below its lug speed under load
  EngineStall,          // engine below its stall speed
  WheelLock,            // a wheel braked to near lock (slip near -1)
  FrontOverspin,        // a driven front wheel spinning
  AwdState,             // the controller changed state (tag: the new state)
  SpeedDip,             // a fall of the travel speed the operator feels
  OutOfRange,           // a model used outside its stated validity
  kCount
};
constexpr int kEventKinds = static_cast<int>(EventKind::kCount);
const char* toString(EventKind k);

struct Event {
  double start_s = 0, end_s = 0;
  EventKind kind = EventKind::AxleFight;
  std::string where;  // axle, wheel, valve, component
  std::string tag;    // warranted / unwarranted, matched / opposite, stall / moving, a state
  double peak = 0;    // the extreme value, in `unit`
  std::string unit;
  bool defect = false;  // one of the defect rules (docs/events.md)
  std::string text;     // one line
  template <class Ar>
  void visit(Ar& ar) {  // for checkpoints (core/archive.h)
    ar(start_s, end_s, kind, where, tag, peak, unit, defect, text);
  }
};

struct EventParams {
  double merge_gap_s, axle_fight_W, skid_slip_difference, skid_slip, skid_lookback_s, divider_hold_s;
  double clutch_mismatch_rpm, direction_floor_rpm, relief_flow_lpm, stall_speed_kmh, cavitation_flow_lpm;
  double cutoff_tolerance_bar, engine_lug_rpm, engine_lug_load, engine_stall_rpm, wheel_lock_slip;
  double front_overspin_slip, min_speed_kmh, speed_dip_kmh, speed_dip_decay_kmh_per_s, tyre_rated_load_N;
  double tyre_radius_m;
  std::vector<double> engine_curve_rpm, engine_curve_Nm;  // the full-load curve (engine.xml)
  static EventParams from(const ParamSet& p);
};

// A condition followed through time: on while it holds, one episode for gaps shorter than the
// merge gap, with its extreme value.
struct Episode {
  bool on = false;
  double start = 0, last = 0, peak = 0, aux = 0;
  // Starts or extends the episode when `cond`; returns true when an episode has just ended
  // (cond false for longer than `gap`): then start..last and peak describe it.
  bool update(bool cond, double t, double value, double gap, bool minimum = false);
  template <class Ar>
  void visit(Ar& ar) {  // for checkpoints (core/archive.h)
    ar(on, start, last, peak, aux);
  }
};

// Counts by kind and the number of defects of a list of events.
std::array<int, kEventKinds> eventCounts(const std::vector<Event>& events);
int defectCount(const std::vector<Event>& events);

class EventMonitor {
 public:
  explicit EventMonitor(const ParamSet& p);
  void begin(const Signals& s);  // the t = 0 state (no events from it)
  void step(const Signals& s);   // after every step
  void finish(double t_s);       // closes what is still open at the end of the run
  const std::vector<Event>& events() const { return events_; }  // those that ended so far
  // Every event up to t_s, what is still open closed there (the monitor itself goes on).
  std::vector<Event> eventsAt(double t_s) const {
    EventMonitor m = *this;
    m.finish(t_s);
    return m.events_;
  }
  // For a HUD: the open episodes' kinds (defects first), else the last event if it ended within
  // `recent_s`; empty when nothing is going on.
  std::string current(double t_s, double recent_s = 2.0) const;
  // Everything that evolves: the clock, the events so far and every open episode (core/archive.h);
  // the thresholds are the scenario's.
  template <class Ar>
  void visit(Ar& ar) {
    ar(t_, events_, fight_, fight_J_, fight_front_brakes_);
    ar(locked_, held_unwarranted_, lock_warranted_, lock_start_, last_skid_, skid_in_lock_s_, lock_peak_, lock_diff0_);
    ar(closing_, wasCapacity_, close_start_, close_mismatch_, close_peak_, close_opposite_, close_wheel_rpm_,
       close_rotor_rpm_);
    ar(relief_, cavitation_, cutoff_, lug_, stall_, cutoffLimit_, prevWe_, lock_, overspin_, state_);
    ar(dipRef_, dipThrottle_, dip_, tyreLoad_, drive_, driveWhat_, driveMax_, dt_);
  }

 private:
  void emit(Event e);
  // The detectors, each after every step; each episode ends through its emitter (also at finish).
  void axleFight(const Signals& s);
  void divider(const Signals& s);
  void clutches(const Signals& s);
  void hydraulics(const Signals& s);
  void engine(const Signals& s);
  void wheels(const Signals& s);
  void controller(const Signals& s);
  void speedDip(const Signals& s);
  void ranges(const Signals& s);
  void emitFight();
  void emitLock(double end);
  void emitClutch(int m, const std::string& how);
  void emitRelief();
  void emitCavitation();
  void emitCutoff();
  void emitLug();
  void emitStall();
  void emitWheelLock(int w);
  void emitOverspin(int m);
  void emitDip();
  void emitTyreLoad(int w);
  void emitDriveRange(int k);
  double movingKmh(const Signals& s) const;

  EventParams p_;
  double t_ = 0;
  std::vector<Event> events_;
  // axle fight
  Episode fight_;
  double fight_J_ = 0, fight_front_brakes_ = 0;
  // divider
  bool locked_ = false, held_unwarranted_ = false, lock_warranted_ = false;
  double lock_start_ = 0, last_skid_ = -1e300, skid_in_lock_s_ = 0, lock_peak_ = 0, lock_diff0_ = 0;
  // hub clutches
  bool closing_[2] = {}, wasCapacity_[2] = {};
  double close_start_[2] = {}, close_mismatch_[2] = {}, close_peak_[2] = {};
  bool close_opposite_[2] = {};
  double close_wheel_rpm_[2] = {}, close_rotor_rpm_[2] = {};
  // hydraulics, engine, wheels
  Episode relief_, cavitation_, cutoff_, lug_, stall_;
  double cutoffLimit_ = 0, prevWe_ = 0;
  Episode lock_[kWheels], overspin_[2];
  // controller
  int state_ = 0;
  // speed dip
  double dipRef_ = 0, dipThrottle_ = 0;
  Episode dip_;
  // validity
  Episode tyreLoad_[kWheels], drive_[FrontDriveSignals::kMaxRangeChecks];
  const char* driveWhat_[FrontDriveSignals::kMaxRangeChecks] = {};
  double driveMax_[FrontDriveSignals::kMaxRangeChecks] = {};
  double dt_ = 0;  // the last step's length
};

}  // namespace gs
