#pragma once
// SAE J1939 frames the AWD ECU reads (thesis sec. 4.2: the machine's controllers talk J1939 over
// CAN). 29-bit identifiers, and the J1939-71 scaling, offsets and special values of the few
// parameters (SPNs) the controller uses. Plain structs and free functions: no heap, no exceptions,
// usable inside the ECU step.
//
// Byte and bit numbering follow J1939-71: "byte 1" is data[0]; "bit 1" is the least significant
// bit of a byte; multi-byte values are little-endian (byte 4 = low byte of SPN 190).
//
// Ranges (J1939-71 sec. 5.1.4), by parameter size:
//   1 byte : 0x00..0xFA valid, 0xFB..0xFD parameter specific (ETC2 gear: 0xFB = park),
//            0xFE error indicator, 0xFF not available
//   2 bytes: 0x0000..0xFAFF valid, 0xFB00..0xFDFF parameter specific / reserved,
//            0xFE00..0xFEFF error indicator, 0xFF00..0xFFFF not available
//   2 bits : 00 off, 01 on, 10 error, 11 not available
#include <cstdint>

namespace gs::j1939 {

// One extended (29-bit) CAN data frame. A frame that was never received has dlc 0.
struct CanFrame {
  std::uint32_t id = 0;  // 29-bit identifier (bits 31..29 zero)
  std::uint8_t dlc = 0;  // J1939 parameter groups used here are always 8 bytes
  std::uint8_t data[8] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
};

// ---- Parameter group numbers and the identifiers the machine uses ---------------------------
constexpr std::uint32_t kPgnEec2 = 61443;   // 0xF003 electronic engine controller 2
constexpr std::uint32_t kPgnEec1 = 61444;   // 0xF004 electronic engine controller 1
constexpr std::uint32_t kPgnEtc2 = 61445;   // 0xF005 electronic transmission controller 2
constexpr std::uint32_t kPgnEec3 = 65247;   // 0xFEDF electronic engine controller 3
constexpr std::uint32_t kPgnCcvs1 = 65265;  // 0xFEF1 cruise control / vehicle speed 1

// Source addresses (J1939 table B2, preferred addresses).
constexpr std::uint8_t kSaEngine1 = 0x00;
constexpr std::uint8_t kSaTransmission1 = 0x03;
constexpr std::uint8_t kSaGlobal = 0xFF;

// Default priorities (J1939-71: EEC1/EEC2 3 — engine control messages; ETC2, CCVS1 6).
constexpr std::uint8_t kPriorityEec = 3;
constexpr std::uint8_t kPriorityEtc2 = 6;
constexpr std::uint8_t kPriorityCcvs1 = 6;
constexpr std::uint8_t kPriorityEec3 = 6;

// Identifier layout: priority (3 bits) | EDP (1) | DP (1) | PF (8) | PS (8) | SA (8).
// PGN = EDP:DP:PF:PS for PDU2 (PF >= 240); for PDU1 (PF < 240) PS is the destination address
// and the PGN's low byte is zero.
struct Identifier {
  std::uint8_t priority = 6;
  std::uint32_t pgn = 0;
  std::uint8_t source = 0xFE;       // 0xFE = null address
  std::uint8_t destination = 0xFF;  // PDU1 only; PDU2 messages are broadcast (0xFF)
};
constexpr std::uint32_t makeId(std::uint8_t priority, std::uint32_t pgn, std::uint8_t source,
                               std::uint8_t destination = kSaGlobal) {
  const std::uint32_t pf = (pgn >> 8) & 0xFFu;
  const std::uint32_t low = pf < 240 ? destination : (pgn & 0xFFu);
  return (std::uint32_t(priority & 7u) << 26) | ((pgn & 0x30000u) << 8) | (pf << 16) |
         (low << 8) | source;
}
Identifier parseId(std::uint32_t id);

constexpr std::uint32_t kIdEec1 = makeId(kPriorityEec, kPgnEec1, kSaEngine1);          // 0x0CF00400
constexpr std::uint32_t kIdEec2 = makeId(kPriorityEec, kPgnEec2, kSaEngine1);          // 0x0CF00300
constexpr std::uint32_t kIdEtc2 = makeId(kPriorityEtc2, kPgnEtc2, kSaTransmission1);   // 0x18F00503
constexpr std::uint32_t kIdCcvs1 = makeId(kPriorityCcvs1, kPgnCcvs1, kSaEngine1);      // 0x18FEF100
constexpr std::uint32_t kIdEec3 = makeId(kPriorityEec3, kPgnEec3, kSaEngine1);         // 0x18FEDF00

// ---- Signal values ---------------------------------------------------------------------------
enum class Status : std::uint8_t { Valid, Special, Error, NotAvailable };

struct Value {
  double v = 0;  // engineering units; 0 unless status is Valid
  Status status = Status::NotAvailable;
  bool valid() const { return status == Status::Valid; }
};
inline Value valid(double v) { return Value{v, Status::Valid}; }

// Two-bit discrete (switch) states.
enum class Switch : std::uint8_t { Off = 0, On = 1, Error = 2, NotAvailable = 3 };

// Gear (SPN 523/524): -125..125 (negative = reverse, 0 = neutral), or park (raw 251).
struct Gear {
  int gear = 0;
  Status status = Status::NotAvailable;  // Special with park = true for raw 251
  bool park = false;
  bool valid() const { return status == Status::Valid; }
};
inline Gear gear(int g) { return Gear{g, Status::Valid, false}; }
inline Gear parkGear() { return Gear{0, Status::Special, true}; }

// EEC1, PGN 61444 (J1939-71):
//   byte 1 bits 1-4 engine torque mode (SPN 899)    -> written 0xF (not available) in bits 1-4
//   byte 2  driver's demand engine % torque, SPN 512: 1 %/bit, offset -125 %, range -125..125
//   byte 3  actual engine % torque,          SPN 513: 1 %/bit, offset -125 %, range -125..125
//   bytes 4-5 engine speed,                  SPN 190: 0.125 rpm/bit, offset 0, 0..8031.875 rpm
//   bytes 6-8 (SPN 1483, 1675, 2432)               -> 0xFF (not available)
struct Eec1 {
  Value driver_demand_torque_pct;
  Value actual_torque_pct;
  Value engine_speed_rpm;
};

// EEC2, PGN 61443: byte 2 accelerator pedal position 1, SPN 91: 0.4 %/bit, 0..100 %.
// (Used for creep mode: the front drive speed follows the throttle.)
struct Eec2 {
  Value accelerator_pedal_pct;
};

// EEC3, PGN 65247:
//   byte 1  nominal friction % torque, SPN 514: 1 %/bit, offset -125 %, range -125..125 (the
//           engine's own friction and accessories, in % of the reference torque; actual % torque
//           SPN 513 minus this is the engine's net brake torque)
//   bytes 2-8 (SPN 515, 519, 2978, ...)                -> 0xFF (not available)
struct Eec3 {
  Value nominal_friction_pct;
};

// ETC2, PGN 61445:
//   byte 1    selected gear, SPN 524: 1 gear/bit, offset -125, 251 = park
//   bytes 2-3 actual gear ratio, SPN 526 (0.001/bit) -> 0xFFFF (not available)
//   byte 4    current gear,  SPN 523: 1 gear/bit, offset -125, 251 = park
//   bytes 5-8 requested / current range (SPN 162, 163, ASCII) -> 0xFF
struct Etc2 {
  Gear selected;
  Gear current;
};

// CCVS1, PGN 65265:
//   byte 1 bits 3-4 parking brake switch, SPN 70
//   bytes 2-3 wheel-based vehicle speed, SPN 84: 1/256 km/h per bit, 0..250.996 km/h
//   byte 4 bits 5-6 brake switch (service brake pedal), SPN 597
//   other fields -> not available (all ones)
struct Ccvs1 {
  Value wheel_speed_kmh;
  Switch parking_brake = Switch::NotAvailable;
  Switch brake = Switch::NotAvailable;
};

// Encoders: round to the nearest count and clamp to the valid range; a Value that is not Valid
// is written as its indicator (Error -> 0xFE / 0xFE00, others -> 0xFF / 0xFFFF).
CanFrame encode(const Eec1& s, std::uint8_t source = kSaEngine1);
CanFrame encode(const Eec2& s, std::uint8_t source = kSaEngine1);
CanFrame encode(const Eec3& s, std::uint8_t source = kSaEngine1);
CanFrame encode(const Etc2& s, std::uint8_t source = kSaTransmission1);
CanFrame encode(const Ccvs1& s, std::uint8_t source = kSaEngine1);

// Decoders: false (and every signal NotAvailable) when the frame is not this PGN or is short.
bool decode(const CanFrame& f, Eec1* out);
bool decode(const CanFrame& f, Eec2* out);
bool decode(const CanFrame& f, Eec3* out);
bool decode(const CanFrame& f, Etc2* out);
bool decode(const CanFrame& f, Ccvs1* out);

// Field-level helpers (exposed for tests and for other parameter groups).
std::uint8_t encodeByte(const Value& v, double resolution, double offset);
std::uint16_t encodeWord(const Value& v, double resolution, double offset);
Value decodeByte(std::uint8_t raw, double resolution, double offset);
Value decodeWord(std::uint16_t raw, double resolution, double offset);
std::uint8_t encodeGear(const Gear& g);
Gear decodeGear(std::uint8_t raw);

}  // namespace gs::j1939
