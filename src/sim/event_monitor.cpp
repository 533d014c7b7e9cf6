#include "sim/event_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/units.h"
#include "powertrain/engine.h"
#include "sim/drive_registry.h"

namespace gs {

namespace {

constexpr double kKmhPerMps = 3.6;

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

int sgn(double x, double floor) { return x > floor ? 1 : (x < -floor ? -1 : 0); }

}  // namespace

const char* toString(EventKind k) {
  switch (k) {
    case EventKind::AxleFight: return "axle_fight";
    case EventKind::DividerLock: return "divider_lock";
    case EventKind::DividerUnlock: return "divider_unlock";
    case EventKind::ClutchClose: return "clutch_close";
    case EventKind::ReliefFlow: return "relief_flow";
    case EventKind::Cavitation: return "cavitation";
    case EventKind::PressureAboveCutoff: return "pressure_above_cutoff";
    case EventKind::EngineLug: return "engine_lug";
    case EventKind::EngineStall: return "engine_stall";
    case EventKind::WheelLock: return "wheel_lock";
    case EventKind::FrontOverspin: return "front_overspin";
    case EventKind::AwdState: return "awd_state";
    case EventKind::SpeedDip: return "speed_dip";
    case EventKind::OutOfRange: return "out_of_range";
    case EventKind::kCount: break;
  }
  return "?";
}

EventParams EventParams::from(const ParamSet& p) {
  EventParams e;
  e.merge_gap_s = p.get("events.merge_gap_s");
  e.axle_fight_W = p.get("events.axle_fight_kW") * 1e3;
  e.skid_slip_difference = p.get("events.skid_slip_difference");
  e.skid_slip = p.get("events.skid_slip");
  e.skid_lookback_s = p.get("events.skid_lookback_s");
  e.divider_hold_s = p.get("events.divider_hold_s");
  e.clutch_mismatch_rpm = p.get("events.clutch_mismatch_rpm");
  e.direction_floor_rpm = p.get("events.direction_floor_rpm");
  e.relief_flow_lpm = p.get("events.relief_flow_lpm");
  e.stall_speed_kmh = p.get("events.stall_speed_kmh");
  e.cavitation_flow_lpm = p.get("events.cavitation_flow_lpm");
  e.cutoff_tolerance_bar = p.get("events.cutoff_tolerance_bar");
  e.engine_lug_rpm = p.get("events.engine_lug_speed_rpm");
  e.engine_lug_load = p.get("events.engine_lug_load_fraction");
  e.engine_curve_rpm = p.vec("engine.max_torque_curve_rpm");
  e.engine_curve_Nm = p.vec("engine.max_torque_curve_Nm");
  e.engine_stall_rpm = p.get("engine.stall_speed_rpm");
  e.wheel_lock_slip = p.get("events.wheel_lock_slip");
  e.front_overspin_slip = p.get("events.front_overspin_slip");
  e.min_speed_kmh = p.get("events.min_speed_kmh");
  e.speed_dip_kmh = p.get("events.speed_dip_kmh");
  e.speed_dip_decay_kmh_per_s = p.get("events.speed_dip_decay_kmh_per_s");
  e.tyre_rated_load_N = p.get("events.tyre_rated_load_N");
  e.tyre_radius_m = p.get("tyre.rolling_radius_m");
  return e;
}

bool Episode::update(bool cond, double t, double value, double gap, bool minimum) {
  if (cond) {
    if (!on) {
      on = true;
      start = t;
      peak = value;
      aux = 0;
    } else if (minimum ? value < peak : value > peak) {
      peak = value;
    }
    last = t;
    return false;
  }
  if (on && t - last >= gap) {
    on = false;
    return true;
  }
  return false;
}

EventMonitor::EventMonitor(const ParamSet& p) : p_(EventParams::from(p)) {}

void EventMonitor::emit(Event e) { events_.push_back(std::move(e)); }

void EventMonitor::begin(const Signals& s) {
  t_ = s.t_s;
  locked_ = s.hyd.diff_lock;
  lock_start_ = t_;
  lock_warranted_ = true;  // a lock already there at t = 0 was set by the scenario (divider_pos)
  for (int m = 0; m < 2; ++m) wasCapacity_[m] = s.hyd.clutch_capacity_Nm[m] > 0;
  state_ = s.hyd.controller_state;
  dipRef_ = std::fabs(s.vehicle_speed_kmh);
  prevWe_ = s.engine_speed_rpm;
  dipThrottle_ = s.in.throttle_pct;
}

void EventMonitor::step(const Signals& s) {
  dt_ = s.t_s - t_;  // the step just taken
  t_ = s.t_s;
  axleFight(s);
  divider(s);
  clutches(s);
  hydraulics(s);
  engine(s);
  wheels(s);
  controller(s);
  speedDip(s);
  ranges(s);
}

double EventMonitor::movingKmh(const Signals& s) const {
  const double wf = std::max(std::fabs(s.wheel_speed_rpm[FL]), std::fabs(s.wheel_speed_rpm[FR]));
  return std::max(std::fabs(s.vehicle_speed_kmh), wf * kRadpsPerRpm * p_.tyre_radius_m * kKmhPerMps);
}

// Power each axle puts into its wheels: front = hub torque x the wheel's speed on its axle, rear =
// each tandem's sprocket torque x its chain's speed (the speeds the drives act at). One positive, the other
// negative: the smaller magnitude circulates (engine -> one axle -> ground -> other axle).
void EventMonitor::axleFight(const Signals& s) {
  const double Pf = s.hyd.wheel_torque_Nm[0] * s.hyd.wheel_joint_speed_radps[0] +
                    s.hyd.wheel_torque_Nm[1] * s.hyd.wheel_joint_speed_radps[1];
  const double Pr = s.sprocket_torque_left_Nm * s.sprocket_speed_left_radps +
                    s.sprocket_torque_right_Nm * s.sprocket_speed_right_radps;
  const double circ = std::max(0.0, std::min(Pf, -Pr)) + std::max(0.0, std::min(Pr, -Pf));
  const bool on = circ > p_.axle_fight_W;
  const bool starting = on && !fight_.on;
  if (fight_.update(on, t_, circ / 1e3, p_.merge_gap_s)) emitFight();
  if (starting) fight_J_ = fight_front_brakes_ = 0;
  if (on) {
    fight_J_ += circ * dt_;
    fight_front_brakes_ += Pf < 0 ? 1 : -1;
  }
}

void EventMonitor::emitFight() {
  const bool frontBrakes = fight_front_brakes_ > 0;
  emit({fight_.start, fight_.last, EventKind::AxleFight, "front/rear", frontBrakes ? "front brakes" : "rear brakes",
        fight_.peak, "kW", true,
        fmt("%.2f kW circulated between the axles (%.2f kJ over %.3f s): ", fight_.peak, fight_J_ / 1e3,
            fight_.last - fight_.start) +
            (frontBrakes ? "the rear drove while the front wheels braked" : "the front drove while the rear braked")});
}

// A front wheel really skids when its true slip departs from the other's, or is far past the
// tyres' peak: true slips are each wheel's own (its ground velocity), so a turn is not a skid.
void EventMonitor::divider(const Signals& s) {
  const double sl = s.slip[FL], sr = s.slip[FR];
  const double diff = std::fabs(sl - sr);
  const bool skid = movingKmh(s) > p_.min_speed_kmh &&
                    (diff > p_.skid_slip_difference || std::max(std::fabs(sl), std::fabs(sr)) > p_.skid_slip);
  if (skid) last_skid_ = t_;
  const bool lockNow = s.hyd.diff_lock;
  if (lockNow && !locked_) {
    locked_ = true;
    lock_start_ = t_;
    lock_warranted_ = t_ - last_skid_ <= p_.skid_lookback_s;
    held_unwarranted_ = false;
    skid_in_lock_s_ = 0;
    lock_peak_ = diff;
    lock_diff0_ = diff;
  } else if (lockNow) {
    lock_peak_ = std::max(lock_peak_, diff);
    if (skid) skid_in_lock_s_ += dt_;
    if (t_ - std::max(lock_start_, last_skid_) > p_.divider_hold_s) held_unwarranted_ = true;
  } else if (locked_) {
    emitLock(t_);
    emit({t_, t_, EventKind::DividerUnlock, "flow divider", skid ? "unwarranted" : "warranted", diff, "slip", false,
          skid ? fmt("unlocked while a front wheel still skids (slip %.3f / %.3f)", sl, sr)
               : fmt("unlocked with both front wheels gripping (slip %.3f / %.3f)", sl, sr)});
  }
}

void EventMonitor::emitLock(double end) {
  locked_ = false;
  const bool ok = lock_warranted_ && !held_unwarranted_;
  const std::string why =
      !lock_warranted_ ? fmt("no front wheel skidded before it (slip difference %.3f <= %.2f)", lock_diff0_,
                             p_.skid_slip_difference)
      : held_unwarranted_ ? fmt("held more than %.1f s after the skid ended", p_.divider_hold_s)
                          : std::string("a front wheel skidded");
  emit({lock_start_, end, EventKind::DividerLock, "flow divider", ok ? "warranted" : "unwarranted", lock_peak_, "slip",
        !ok,
        fmt("divider locked %.2f s, a front wheel skidding %.2f s of it (largest slip difference %.3f): ",
            end - lock_start_, skid_in_lock_s_, lock_peak_) + why});
}

// A hub clutch closes when its capacity rises from zero: the rotor (motor / hub ratio) and the
// wheel should then turn alike, the same way.
void EventMonitor::clutches(const Signals& s) {
  const FrontDriveSignals& h = s.hyd;
  if (h.hub_ratio <= 0) return;
  const double floor = p_.direction_floor_rpm;
  for (int m = 0; m < 2; ++m) {
    const double wheel = h.wheel_joint_speed_radps[m] * kRpmPerRadps;  // on its axle, as the hub sees it
    const double rotor = h.motor_speed_rpm[m] / h.hub_ratio;          // wheel side
    const double mismatch = std::fabs(h.motor_speed_rpm[m] - h.hub_ratio * wheel);
    const bool cap = h.clutch_capacity_Nm[m] > 0;
    if (cap && !wasCapacity_[m]) {
      closing_[m] = true;
      close_start_[m] = t_;
      close_mismatch_[m] = close_peak_[m] = mismatch;
      close_opposite_[m] = sgn(wheel, floor) * sgn(rotor, floor) < 0;
      close_wheel_rpm_[m] = wheel;
      close_rotor_rpm_[m] = rotor;
    }
    wasCapacity_[m] = cap;
    if (!closing_[m]) continue;
    close_peak_[m] = std::max(close_peak_[m], mismatch);
    if (h.clutch_locked[m]) emitClutch(m, fmt(", locked after %.3f s", t_ - close_start_[m]));
    else if (!cap) emitClutch(m, ", opened again before it locked");
  }
}

void EventMonitor::emitClutch(int m, const std::string& how) {
  closing_[m] = false;
  const bool bad = close_opposite_[m] || close_mismatch_[m] > p_.clutch_mismatch_rpm;
  emit({close_start_[m], t_, EventKind::ClutchClose, m == 0 ? "hub clutch fl" : "hub clutch fr",
        close_opposite_[m] ? "opposite" : "matched", close_mismatch_[m], "rpm", bad,
        fmt("closed with the rotor at %.1f rpm against the wheel's %.1f rpm (wheel side): %.0f rpm motor-side "
            "mismatch (largest %.0f)",
            close_rotor_rpm_[m], close_wheel_rpm_[m], close_mismatch_[m], close_peak_[m]) +
            (close_opposite_[m] ? ", turning the other way" : "") + how});
}

void EventMonitor::hydraulics(const Signals& s) {
  const FrontDriveSignals& h = s.hyd;
  const bool relief = h.relief_flow_lpm > p_.relief_flow_lpm;
  if (relief_.update(relief, t_, h.relief_flow_lpm, p_.merge_gap_s)) emitRelief();
  if (relief) relief_.aux = std::max(relief_.aux, movingKmh(s));
  if (cavitation_.update(h.cavitation_flow_lpm > p_.cavitation_flow_lpm, t_, h.cavitation_flow_lpm, p_.merge_gap_s))
    emitCavitation();
  const bool above = h.pressure_limit_bar > 0 && h.pressure_high_bar > h.pressure_limit_bar + p_.cutoff_tolerance_bar;
  if (cutoff_.update(above, t_, h.pressure_high_bar, p_.merge_gap_s)) emitCutoff();
  if (above) cutoffLimit_ = h.pressure_limit_bar;
}

void EventMonitor::emitRelief() {
  const bool stall = relief_.aux < p_.stall_speed_kmh;
  emit({relief_.start, relief_.last, EventKind::ReliefFlow, "cross-port relief", stall ? "stall" : "moving",
        relief_.peak, "L/min", !stall,
        fmt("up to %.1f L/min over the relief for %.3f s, ", relief_.peak, relief_.last - relief_.start) +
            (stall ? std::string("at a stall against a load (the relief holds the pressure)")
                   : fmt("with the machine or its front wheels moving at up to %.2f km/h", relief_.aux))});
}

void EventMonitor::emitCavitation() {
  emit({cavitation_.start, cavitation_.last, EventKind::Cavitation, "front drive low side", "", cavitation_.peak,
        "L/min", true,
        fmt("the low side lacked up to %.1f L/min for %.3f s: the motors drew more oil than the charge circuit gave",
            cavitation_.peak, cavitation_.last - cavitation_.start)});
}

void EventMonitor::emitCutoff() {
  emit({cutoff_.start, cutoff_.last, EventKind::PressureAboveCutoff, "high-pressure line", "", cutoff_.peak, "bar",
        false,
        fmt("up to %.0f bar for %.3f s, above the drive's %.0f bar limit", cutoff_.peak, cutoff_.last - cutoff_.start,
            cutoffLimit_)});
}

void EventMonitor::engine(const Signals& s) {
  // Lugging: at full load below the lug speed, the load pulling the speed down (a free
  // acceleration from idle is at full load too, but rising).
  const double we = s.engine_speed_rpm;
  const double full = interpolateTable(p_.engine_curve_rpm, p_.engine_curve_Nm, we);
  const bool loaded = we < p_.engine_lug_rpm && we >= p_.engine_stall_rpm && s.engine_torque_Nm >= p_.engine_lug_load * full;
  const bool lug = loaded && (lug_.on || we < prevWe_);
  prevWe_ = we;
  if (lug_.update(lug, t_, we, p_.merge_gap_s, true)) emitLug();
  if (stall_.update(we < p_.engine_stall_rpm, t_, we, p_.merge_gap_s, true)) emitStall();
}

void EventMonitor::emitLug() {
  emit({lug_.start, lug_.last, EventKind::EngineLug, "engine", "", lug_.peak, "rpm", false,
        fmt("pulled down to %.0f rpm under load for %.3f s (lug speed %.0f rpm)", lug_.peak, lug_.last - lug_.start,
            p_.engine_lug_rpm)});
}

void EventMonitor::emitStall() {
  emit({stall_.start, stall_.last, EventKind::EngineStall, "engine", "", stall_.peak, "rpm", true,
        fmt("stalled: below %.0f rpm for %.3f s", p_.engine_stall_rpm, stall_.last - stall_.start)});
}

void EventMonitor::wheels(const Signals& s) {
  const bool moving = std::fabs(s.vehicle_speed_kmh) > p_.min_speed_kmh;
  for (int w = 0; w < kWheels; ++w)
    if (lock_[w].update(moving && s.slip[w] < -p_.wheel_lock_slip, t_, s.slip[w], p_.merge_gap_s, true))
      emitWheelLock(w);
  for (int m = 0; m < 2; ++m) {
    // Driven and really turning: at a crawl practical slip is ill-defined (a creeping wheel reads 1).
    const int w = m == 0 ? FL : FR;
    const bool turning = std::fabs(s.wheel_speed_rpm[w]) * kRadpsPerRpm * p_.tyre_radius_m * kKmhPerMps > p_.min_speed_kmh;
    const bool driven = s.hyd.clutch_capacity_Nm[m] > 0 && turning;
    if (overspin_[m].update(driven && s.slip[w] > p_.front_overspin_slip, t_, s.slip[w], p_.merge_gap_s))
      emitOverspin(m);
  }
}

void EventMonitor::emitWheelLock(int w) {
  emit({lock_[w].start, lock_[w].last, EventKind::WheelLock, std::string("wheel ") + kWheelNames[w], "",
        lock_[w].peak, "slip", false, fmt("braked to slip %.2f for %.3f s", lock_[w].peak, lock_[w].last - lock_[w].start)});
}

void EventMonitor::emitOverspin(int m) {
  const Episode& e = overspin_[m];
  emit({e.start, e.last, EventKind::FrontOverspin, std::string("wheel ") + kWheelNames[m == 0 ? FL : FR], "", e.peak,
        "slip", false, fmt("driven front wheel spinning at slip up to %.2f for %.3f s", e.peak, e.last - e.start)});
}

void EventMonitor::controller(const Signals& s) {
  const int st = s.hyd.controller_state;
  if (st == state_) return;
  const std::string from = frontDriveStateName(state_), to = frontDriveStateName(st);
  const unsigned r = s.hyd.controller_reasons;
  emit({t_, t_, EventKind::AwdState, "ecu", to, double(st), "state", false,
        from + " -> " + to + (r ? " (not driving: " + frontDriveReasonText(r) + ")" : std::string())});
  state_ = st;
}

// The recent maximum of the travel speed, forgetting slowly; the throttle lowered or a brake
// starts it afresh (a dip the operator asked for is no dip).
void EventMonitor::speedDip(const Signals& s) {
  const double v = std::fabs(s.vehicle_speed_kmh);
  const double throttle = s.in.throttle_pct;
  if (s.in.brake_pct > 0 || throttle < dipThrottle_ - 1.0) {
    dipRef_ = v;
    dipThrottle_ = throttle;
  } else {
    dipRef_ = std::max(v, dipRef_ - p_.speed_dip_decay_kmh_per_s * dt_);
    if (v >= dipRef_) dipThrottle_ = throttle;
  }
  const double dip = dipRef_ - v;
  if (dip_.update(dipRef_ > p_.min_speed_kmh && dip > p_.speed_dip_kmh, t_, dip, p_.merge_gap_s)) emitDip();
}

void EventMonitor::emitDip() {
  emit({dip_.start, dip_.last, EventKind::SpeedDip, "travel speed", "", dip_.peak, "km/h", false,
        fmt("the travel speed fell %.2f km/h below its recent maximum with the throttle held and no brake, over %.3f s",
            dip_.peak, dip_.last - dip_.start)});
}

void EventMonitor::ranges(const Signals& s) {
  for (int w = 0; w < kWheels; ++w)
    if (tyreLoad_[w].update(s.normal_N[w] > p_.tyre_rated_load_N, t_, s.normal_N[w], p_.merge_gap_s))
      emitTyreLoad(w);
  for (int k = 0; k < s.hyd.range_checks; ++k) {
    const FrontDriveSignals::RangeCheck& c = s.hyd.range[k];
    driveWhat_[k] = c.what;
    driveMax_[k] = c.max;
    if (drive_[k].update(c.value > c.max, t_, c.value, p_.merge_gap_s)) emitDriveRange(k);
  }
}

void EventMonitor::emitTyreLoad(int w) {
  const Episode& e = tyreLoad_[w];
  emit({e.start, e.last, EventKind::OutOfRange, std::string("tyre ") + kWheelNames[w], "tyre load", e.peak, "N", false,
        fmt("tyre load up to %.0f N for %.3f s, above the %.0f N the tyre model is calibrated for", e.peak,
            e.last - e.start, p_.tyre_rated_load_N)});
}

void EventMonitor::emitDriveRange(int k) {
  const Episode& e = drive_[k];
  emit({e.start, e.last, EventKind::OutOfRange, driveWhat_[k], "drive", e.peak, "", false,
        std::string(driveWhat_[k]) + fmt(" up to %.0f for %.3f s, above its rated %.0f", e.peak, e.last - e.start,
                                         driveMax_[k])});
}

// What is still open at the end of the run ends there, through the same emitters.
void EventMonitor::finish(double t_s) {
  t_ = t_s;
  auto close = [](Episode& e) {
    const bool was = e.on;
    e.on = false;
    return was;
  };
  if (close(fight_)) emitFight();
  if (locked_) emitLock(t_s);
  for (int m = 0; m < 2; ++m)
    if (closing_[m]) emitClutch(m, ", still slipping at the end of the run");
  if (close(relief_)) emitRelief();
  if (close(cavitation_)) emitCavitation();
  if (close(cutoff_)) emitCutoff();
  if (close(lug_)) emitLug();
  if (close(stall_)) emitStall();
  for (int w = 0; w < kWheels; ++w) {
    if (close(lock_[w])) emitWheelLock(w);
    if (close(tyreLoad_[w])) emitTyreLoad(w);
  }
  for (int m = 0; m < 2; ++m)
    if (close(overspin_[m])) emitOverspin(m);
  if (close(dip_)) emitDip();
  for (int k = 0; k < FrontDriveSignals::kMaxRangeChecks; ++k)
    if (close(drive_[k])) emitDriveRange(k);
  std::stable_sort(events_.begin(), events_.end(),
                   [](const Event& a, const Event& b) { return a.start_s < b.start_s; });
}

std::array<int, kEventKinds> eventCounts(const std::vector<Event>& events) {
  std::array<int, kEventKinds> c{};
  for (const Event& e : events) ++c[static_cast<int>(e.kind)];
  return c;
}

int defectCount(const std::vector<Event>& events) {
  return static_cast<int>(std::count_if(events.begin(), events.end(), [](const Event& e) { return e.defect; }));
}

std::string EventMonitor::current(double t, double recent_s) const {
  std::string open;
  auto add = [&](bool on, EventKind k) {
    if (on && open.find(toString(k)) == std::string::npos) open += (open.empty() ? "" : " ") + std::string(toString(k));
  };
  add(fight_.on, EventKind::AxleFight);
  add(cavitation_.on, EventKind::Cavitation);
  add(relief_.on, EventKind::ReliefFlow);
  add(stall_.on, EventKind::EngineStall);
  add(locked_, EventKind::DividerLock);
  add(closing_[0] || closing_[1], EventKind::ClutchClose);
  add(lug_.on, EventKind::EngineLug);
  add(overspin_[0].on || overspin_[1].on, EventKind::FrontOverspin);
  add(dip_.on, EventKind::SpeedDip);
  if (!open.empty()) return open;
  for (auto it = events_.rbegin(); it != events_.rend(); ++it) {
    if (it->kind == EventKind::AwdState) continue;
    if (t - it->end_s <= recent_s) return toString(it->kind);
    break;
  }
  return "";
}

}  // namespace gs
