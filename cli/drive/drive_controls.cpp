#include "cli/drive/drive_controls.h"

#include <cctype>

#include <algorithm>

namespace gs::drive {

const std::vector<KeyName>& keyNames() {
  static const std::vector<KeyName> k = {
      {"w", Key::ThrottleUp},   {"up", Key::ThrottleUp},     {"s", Key::ThrottleDown}, {"down", Key::ThrottleDown},
      {"space", Key::Brake},    {"i", Key::Inching},         {"e", Key::GearUp},       {"q", Key::GearDown},
      {"r", Key::Direction},    {"a", Key::SteerLeft},       {"left", Key::SteerLeft}, {"d", Key::SteerRight},
      {"right", Key::SteerRight}, {"x", Key::SteerCentre},   {"f", Key::Awd},          {"l", Key::DiffLock},
      {"m", Key::Mode},         {"b", Key::BladeMore},       {"v", Key::BladeLess},    {"c", Key::Camera},
      {"p", Key::Pause},        {"h", Key::Help},            {"f1", Key::Help},        {"escape", Key::Quit},
      {"esc", Key::Quit},  // as the help names it
      {"j", Key::WheelLeft},    {"k", Key::WheelRight},      {"u", Key::LeanLeft},     {"o", Key::LeanRight},
  };
  return k;
}

bool keyFromName(const std::string& name, Key& out) {
  // Case-insensitive, so a key script may name a key as the help shows it ("W", "Space", "Esc").
  std::string lower = name;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const KeyName& k : keyNames())
    if (lower == k.name) {
      out = k.key;
      return true;
    }
  return false;
}

namespace {

const char* kHelp[][2] = {
    {"W / Up", "throttle up (hand lever, held)"}, {"S / Down", "throttle down"},
    {"Space", "service brake (held)"},           {"I", "inching pedal: clutch open (held)"},
    {"E / Q", "gear up / down"},                 {"R", "direction forward / reverse"},
    {"A / Left", "steer left (articulation, held)"}, {"D / Right", "steer right"},
    {"J / K", "front wheels steer left / right (held)"}, {"U / O", "front wheels lean left / right (held)"},
    {"X", "steering straight (frames, wheels, lean)"}, {"F", "AWD button"},
    {"L", "rear differential lock"},             {"M", "mode: work, travel, creep, park"},
    {"B / V", "blade draft up / down (held)"},   {"C", "camera"},
    {"P", "pause"},                              {"H / F1", "this help"},
    {"Esc", "quit (writes timeseries.csv, summary.json)"},
};

}  // namespace

void helpColumns(std::string& keys, std::string& actions) {
  keys.clear();
  actions.clear();
  for (const auto& h : kHelp) {
    keys += std::string(keys.empty() ? "" : "\n") + h[0];
    actions += std::string(actions.empty() ? "" : "\n") + h[1];
  }
}

std::string helpText() {
  std::string t;
  for (const auto& h : kHelp) {
    std::string k = h[0];
    k.resize(12, ' ');
    t += "  " + k + h[1] + "\n";
  }
  return t;
}

namespace {

int gearUp(int g, int direction) {
  if (g == 0) return direction < 0 ? -1 : 1;
  return g > 0 ? std::min(g + 1, 6) : std::max(g - 1, -3);
}

int gearDown(int g) { return g > 0 ? g - 1 : g < 0 ? g + 1 : 0; }

Mode nextMode(Mode m) {
  switch (m) {
    case Mode::Work: return Mode::Travel;
    case Mode::Travel: return Mode::Creep;
    case Mode::Creep: return Mode::Park;
    case Mode::Park: return Mode::Work;
  }
  return Mode::Work;
}

}  // namespace

void DriveControls::press(Key k, const OperatorInputs& now) {
  held_[static_cast<int>(k)] = true;
  switch (k) {
    case Key::Brake: o_.brake_pct = 100; break;
    case Key::Inching: o_.inching_pct = 100; break;
    case Key::GearUp: o_.gear = gearUp(now.gear, now.direction); break;
    case Key::GearDown: o_.gear = gearDown(now.gear); break;
    case Key::Direction:
      // In gear: the same gear the other way (reverse has three); in neutral: the creep lever.
      if (now.gear != 0) o_.gear = now.gear > 0 ? -std::min(now.gear, 3) : -now.gear;
      else o_.direction = -now.direction;
      break;
    case Key::SteerCentre:
      o_.steer_deg = 0;
      o_.wheel_steer_deg = 0;
      o_.lean_deg = 0;
      break;
    case Key::Awd: o_.awd = !now.awd; break;
    case Key::DiffLock: o_.diff_lock = !now.diff_lock; break;
    case Key::Mode: o_.mode = nextMode(now.mode); break;
    default: break;  // levers move in update(); window keys are the window's
  }
}

void DriveControls::release(Key k) {
  held_[static_cast<int>(k)] = false;
  if (k == Key::Brake) o_.brake_pct = 0;
  if (k == Key::Inching) o_.inching_pct = 0;
}

void DriveControls::update(double dt, const OperatorInputs& now) {
  auto lever = [&](Key up, Key down, std::optional<double>& ch, double from, double rate, double lo, double hi) {
    const double dir = (held(up) ? 1.0 : 0.0) - (held(down) ? 1.0 : 0.0);
    if (dir != 0) ch = std::clamp(ch.value_or(from) + dir * rate * dt, lo, hi);
  };
  lever(Key::ThrottleUp, Key::ThrottleDown, o_.throttle_pct, now.throttle_pct, rate_.throttle_pct_per_s, 0, 100);
  lever(Key::SteerLeft, Key::SteerRight, o_.steer_deg, now.steer_deg, rate_.steer_deg_per_s, -kArticulationMaxDeg,
        kArticulationMaxDeg);
  lever(Key::WheelLeft, Key::WheelRight, o_.wheel_steer_deg, now.wheel_steer_deg, rate_.wheel_steer_deg_per_s,
        -kWheelSteerMaxDeg, kWheelSteerMaxDeg);
  lever(Key::LeanLeft, Key::LeanRight, o_.lean_deg, now.lean_deg, rate_.lean_deg_per_s, -kLeanMaxDeg, kLeanMaxDeg);
  lever(Key::BladeMore, Key::BladeLess, o_.blade_force_N, now.blade_force_N, rate_.blade_N_per_s, 0, 5e5);
}

}  // namespace gs::drive
