#include "hydrostatic/ecu/j1939.h"

#include <cmath>

namespace gs::j1939 {

namespace {

constexpr std::uint8_t kByteMaxValid = 0xFA;
constexpr std::uint16_t kWordMaxValid = 0xFAFF;
constexpr std::uint8_t kGearPark = 251;

std::uint8_t lo(std::uint16_t w) { return static_cast<std::uint8_t>(w & 0xFFu); }
std::uint8_t hi(std::uint16_t w) { return static_cast<std::uint8_t>(w >> 8); }
std::uint16_t word(std::uint8_t low, std::uint8_t high) {
  return static_cast<std::uint16_t>(low | (high << 8));
}

// Nearest count of (v - offset) / resolution, clamped to 0..max.
unsigned counts(double v, double resolution, double offset, unsigned max) {
  const double c = std::nearbyint((v - offset) / resolution);
  if (!(c > 0)) return 0;  // also NaN
  if (c >= max) return max;
  return static_cast<unsigned>(c);
}

bool header(const CanFrame& f, std::uint32_t pgn) {
  return f.dlc >= 8 && parseId(f.id).pgn == pgn;
}

CanFrame blank(std::uint8_t priority, std::uint32_t pgn, std::uint8_t source) {
  CanFrame f;
  f.id = makeId(priority, pgn, source);
  f.dlc = 8;
  return f;  // data all 0xFF: every field not available until written
}

Switch decodeSwitch(std::uint8_t byte, int first_bit) {  // first_bit 1-based (J1939 numbering)
  return static_cast<Switch>((byte >> (first_bit - 1)) & 3u);
}
void encodeSwitch(std::uint8_t* byte, int first_bit, Switch s) {
  const int sh = first_bit - 1;
  *byte = static_cast<std::uint8_t>((*byte & ~(3u << sh)) | ((static_cast<unsigned>(s) & 3u) << sh));
}

}  // namespace

Identifier parseId(std::uint32_t id) {
  Identifier r;
  r.priority = static_cast<std::uint8_t>((id >> 26) & 7u);
  const std::uint32_t dp = (id >> 24) & 3u;  // EDP, DP
  const std::uint32_t pf = (id >> 16) & 0xFFu;
  const std::uint32_t ps = (id >> 8) & 0xFFu;
  r.source = static_cast<std::uint8_t>(id & 0xFFu);
  if (pf < 240) {
    r.pgn = (dp << 16) | (pf << 8);
    r.destination = static_cast<std::uint8_t>(ps);
  } else {
    r.pgn = (dp << 16) | (pf << 8) | ps;
    r.destination = kSaGlobal;
  }
  return r;
}

std::uint8_t encodeByte(const Value& v, double resolution, double offset) {
  switch (v.status) {
    case Status::Valid: return static_cast<std::uint8_t>(counts(v.v, resolution, offset, kByteMaxValid));
    case Status::Error: return 0xFE;
    default: return 0xFF;
  }
}

std::uint16_t encodeWord(const Value& v, double resolution, double offset) {
  switch (v.status) {
    case Status::Valid: return static_cast<std::uint16_t>(counts(v.v, resolution, offset, kWordMaxValid));
    case Status::Error: return 0xFE00;
    default: return 0xFFFF;
  }
}

Value decodeByte(std::uint8_t raw, double resolution, double offset) {
  if (raw <= kByteMaxValid) return Value{raw * resolution + offset, Status::Valid};
  if (raw == 0xFE) return Value{0, Status::Error};
  if (raw == 0xFF) return Value{0, Status::NotAvailable};
  return Value{0, Status::Special};
}

Value decodeWord(std::uint16_t raw, double resolution, double offset) {
  if (raw <= kWordMaxValid) return Value{raw * resolution + offset, Status::Valid};
  const std::uint8_t h = hi(raw);
  if (h == 0xFE) return Value{0, Status::Error};
  if (h == 0xFF) return Value{0, Status::NotAvailable};
  return Value{0, Status::Special};
}

std::uint8_t encodeGear(const Gear& g) {
  if (g.park) return kGearPark;
  return encodeByte(Value{static_cast<double>(g.gear), g.status}, 1.0, -125.0);
}

Gear decodeGear(std::uint8_t raw) {
  if (raw == kGearPark) return parkGear();
  const Value v = decodeByte(raw, 1.0, -125.0);
  return Gear{v.valid() ? static_cast<int>(v.v) : 0, v.status, false};
}

// ---- EEC1 -----------------------------------------------------------------------------------
CanFrame encode(const Eec1& s, std::uint8_t source) {
  CanFrame f = blank(kPriorityEec, kPgnEec1, source);
  f.data[1] = encodeByte(s.driver_demand_torque_pct, 1.0, -125.0);  // SPN 512
  f.data[2] = encodeByte(s.actual_torque_pct, 1.0, -125.0);         // SPN 513
  const std::uint16_t n = encodeWord(s.engine_speed_rpm, 0.125, 0.0);  // SPN 190
  f.data[3] = lo(n);
  f.data[4] = hi(n);
  return f;
}

bool decode(const CanFrame& f, Eec1* out) {
  *out = Eec1{};
  if (!header(f, kPgnEec1)) return false;
  out->driver_demand_torque_pct = decodeByte(f.data[1], 1.0, -125.0);
  out->actual_torque_pct = decodeByte(f.data[2], 1.0, -125.0);
  out->engine_speed_rpm = decodeWord(word(f.data[3], f.data[4]), 0.125, 0.0);
  return true;
}

// ---- EEC2 -----------------------------------------------------------------------------------
CanFrame encode(const Eec2& s, std::uint8_t source) {
  CanFrame f = blank(kPriorityEec, kPgnEec2, source);
  f.data[1] = encodeByte(s.accelerator_pedal_pct, 0.4, 0.0);  // SPN 91
  return f;
}

bool decode(const CanFrame& f, Eec2* out) {
  *out = Eec2{};
  if (!header(f, kPgnEec2)) return false;
  out->accelerator_pedal_pct = decodeByte(f.data[1], 0.4, 0.0);
  return true;
}

// ---- EEC3 -----------------------------------------------------------------------------------
CanFrame encode(const Eec3& s, std::uint8_t source) {
  CanFrame f = blank(kPriorityEec3, kPgnEec3, source);
  f.data[0] = encodeByte(s.nominal_friction_pct, 1.0, -125.0);  // SPN 514
  return f;
}

bool decode(const CanFrame& f, Eec3* out) {
  *out = Eec3{};
  if (!header(f, kPgnEec3)) return false;
  out->nominal_friction_pct = decodeByte(f.data[0], 1.0, -125.0);
  return true;
}

// ---- ETC2 -----------------------------------------------------------------------------------
CanFrame encode(const Etc2& s, std::uint8_t source) {
  CanFrame f = blank(kPriorityEtc2, kPgnEtc2, source);
  f.data[0] = encodeGear(s.selected);  // SPN 524
  f.data[3] = encodeGear(s.current);   // SPN 523
  return f;
}

bool decode(const CanFrame& f, Etc2* out) {
  *out = Etc2{};
  if (!header(f, kPgnEtc2)) return false;
  out->selected = decodeGear(f.data[0]);
  out->current = decodeGear(f.data[3]);
  return true;
}

// ---- CCVS1 ----------------------------------------------------------------------------------
CanFrame encode(const Ccvs1& s, std::uint8_t source) {
  CanFrame f = blank(kPriorityCcvs1, kPgnCcvs1, source);
  encodeSwitch(&f.data[0], 3, s.parking_brake);                   // SPN 70
  const std::uint16_t v = encodeWord(s.wheel_speed_kmh, 1.0 / 256.0, 0.0);  // SPN 84
  f.data[1] = lo(v);
  f.data[2] = hi(v);
  encodeSwitch(&f.data[3], 5, s.brake);                           // SPN 597
  return f;
}

bool decode(const CanFrame& f, Ccvs1* out) {
  *out = Ccvs1{};
  if (!header(f, kPgnCcvs1)) return false;
  out->parking_brake = decodeSwitch(f.data[0], 3);
  out->wheel_speed_kmh = decodeWord(word(f.data[1], f.data[2]), 1.0 / 256.0, 0.0);
  out->brake = decodeSwitch(f.data[3], 5);
  return true;
}

}  // namespace gs::j1939
