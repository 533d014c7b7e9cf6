// J1939 codec tests. The expected bytes are written by hand from the J1939-71 scaling of each
// SPN (resolution, offset, byte position, little-endian) and the 29-bit identifier layout, not
// produced by the encoder; decoding is checked against the same hand values. Exact comparisons:
// every value used is a whole number of counts, so encode/decode are exact in binary floating point.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "hydrostatic/ecu/j1939.h"

namespace gs::j1939 {
namespace {

void expectBytes(const CanFrame& f, std::initializer_list<int> bytes) {
  ASSERT_EQ(f.dlc, 8);
  int i = 0;
  for (int b : bytes) {
    EXPECT_EQ(f.data[i], b) << "byte " << (i + 1);
    ++i;
  }
}

CanFrame frame(std::uint32_t id, std::initializer_list<int> bytes) {
  CanFrame f;
  f.id = id;
  f.dlc = 8;
  int i = 0;
  for (int b : bytes) f.data[i++] = static_cast<std::uint8_t>(b);
  return f;
}

TEST(EcuJ1939, IdentifiersOfTheFrames) {
  // priority << 26 | PGN << 8 | SA: EEC1 3, 0xF004, engine 0x00; ETC2 6, 0xF005, transmission
  // 0x03; CCVS1 6, 0xFEF1, engine; EEC2 3, 0xF003, engine.
  EXPECT_EQ(kIdEec1, 0x0CF00400u);
  EXPECT_EQ(kIdEtc2, 0x18F00503u);
  EXPECT_EQ(kIdCcvs1, 0x18FEF100u);
  EXPECT_EQ(kIdEec2, 0x0CF00300u);
  EXPECT_EQ(kPgnEec1, 0xF004u);
  EXPECT_EQ(kPgnEtc2, 0xF005u);
  EXPECT_EQ(kPgnCcvs1, 0xFEF1u);

  const Identifier e = parseId(0x0CF00400u);
  EXPECT_EQ(e.priority, 3);
  EXPECT_EQ(e.pgn, 61444u);
  EXPECT_EQ(e.source, 0x00);
  EXPECT_EQ(e.destination, 0xFF);
  // PDU1 (PF < 240): the PS byte is a destination, not part of the PGN. Request (PGN 59904 =
  // 0xEA00) from 0x2A to the transmission 0x03 at priority 6: 0x18EA032A.
  EXPECT_EQ(makeId(6, 59904, 0x2A, 0x03), 0x18EA032Au);
  const Identifier r = parseId(0x18EA032Au);
  EXPECT_EQ(r.pgn, 59904u);
  EXPECT_EQ(r.destination, 0x03);
  EXPECT_EQ(r.source, 0x2A);
  // Data page bit: PGN 0x1F004 -> bit 24 set.
  EXPECT_EQ(makeId(3, 0x1F004, 0), 0x0DF00400u);
  EXPECT_EQ(parseId(0x0DF00400u).pgn, 0x1F004u);
}

TEST(EcuJ1939, Eec1KnownBytes) {
  // 1500 rpm / 0.125 = 12000 = 0x2EE0 -> byte 4 0xE0, byte 5 0x2E; actual 45 % + 125 = 170 =
  // 0xAA (byte 3); driver's demand 50 % + 125 = 175 = 0xAF (byte 2); the rest not available.
  const CanFrame f = encode(Eec1{valid(50), valid(45), valid(1500)});
  EXPECT_EQ(f.id, 0x0CF00400u);
  expectBytes(f, {0xFF, 0xAF, 0xAA, 0xE0, 0x2E, 0xFF, 0xFF, 0xFF});

  Eec1 d;
  ASSERT_TRUE(decode(frame(0x0CF00400u, {0xFF, 0x69, 0x00, 0x01, 0x19, 0xFF, 0xFF, 0xFF}), &d));
  EXPECT_EQ(d.driver_demand_torque_pct.v, -20.0);  // 0x69 = 105 - 125
  EXPECT_EQ(d.actual_torque_pct.v, -125.0);        // 0x00
  EXPECT_EQ(d.engine_speed_rpm.v, 800.125);        // 0x1901 = 6401 x 0.125
  EXPECT_TRUE(d.engine_speed_rpm.valid());

  // Range ends: 8031.875 rpm = 0xFAFF; 125 % = 250 = 0xFA; beyond them the encoder clamps.
  expectBytes(encode(Eec1{valid(125), valid(-125), valid(8031.875)}),
              {0xFF, 0xFA, 0x00, 0xFF, 0xFA, 0xFF, 0xFF, 0xFF});
  expectBytes(encode(Eec1{valid(300), valid(-200), valid(9000)}),
              {0xFF, 0xFA, 0x00, 0xFF, 0xFA, 0xFF, 0xFF, 0xFF});
}

TEST(EcuJ1939, Etc2KnownBytes) {
  // gear + 125: F3 = 128 = 0x80, neutral 0x7D, R1 = 124 = 0x7C, park 251 = 0xFB.
  expectBytes(encode(Etc2{gear(3), gear(3)}), {0x80, 0xFF, 0xFF, 0x80, 0xFF, 0xFF, 0xFF, 0xFF});
  expectBytes(encode(Etc2{gear(-1), gear(0)}), {0x7C, 0xFF, 0xFF, 0x7D, 0xFF, 0xFF, 0xFF, 0xFF});
  expectBytes(encode(Etc2{parkGear(), parkGear()}), {0xFB, 0xFF, 0xFF, 0xFB, 0xFF, 0xFF, 0xFF, 0xFF});
  EXPECT_EQ(encode(Etc2{}).id, 0x18F00503u);

  Etc2 d;
  ASSERT_TRUE(decode(frame(0x18F00503u, {0x83, 0xFF, 0xFF, 0x7A, 0xFF, 0xFF, 0xFF, 0xFF}), &d));
  EXPECT_EQ(d.selected.gear, 6);  // 0x83 = 131
  EXPECT_TRUE(d.selected.valid());
  EXPECT_EQ(d.current.gear, -3);  // 0x7A = 122
  ASSERT_TRUE(decode(frame(0x18F00503u, {0xFB, 0xFF, 0xFF, 0xFE, 0xFF, 0xFF, 0xFF, 0xFF}), &d));
  EXPECT_TRUE(d.selected.park);
  EXPECT_EQ(d.selected.status, Status::Special);
  EXPECT_EQ(d.current.status, Status::Error);
}

TEST(EcuJ1939, Ccvs1KnownBytes) {
  // 8.5 km/h x 256 = 2176 = 0x0880 -> byte 2 0x80, byte 3 0x08. Brake switch on = 01 in byte 4
  // bits 5-6, the other pairs 11: 0b1101'1111 = 0xDF. Parking brake off = 00 in byte 1 bits 3-4:
  // 0b1111'0011 = 0xF3.
  Ccvs1 c;
  c.wheel_speed_kmh = valid(8.5);
  c.brake = Switch::On;
  c.parking_brake = Switch::Off;
  const CanFrame f = encode(c);
  EXPECT_EQ(f.id, 0x18FEF100u);
  expectBytes(f, {0xF3, 0x80, 0x08, 0xDF, 0xFF, 0xFF, 0xFF, 0xFF});

  Ccvs1 d;
  // 0x2800 / 256 = 40 km/h; byte 4 = 0xEF: bits 5-6 = 10 (error).
  ASSERT_TRUE(decode(frame(0x18FEF100u, {0xF7, 0x00, 0x28, 0xEF, 0xFF, 0xFF, 0xFF, 0xFF}), &d));
  EXPECT_EQ(d.wheel_speed_kmh.v, 40.0);
  EXPECT_EQ(d.brake, Switch::Error);
  EXPECT_EQ(d.parking_brake, Switch::On);  // 0xF7: bits 3-4 = 01
  // A different source address (brake controller 0x0B) is still CCVS1.
  EXPECT_TRUE(decode(frame(0x18FEF10Bu, {0xFF, 0x00, 0x01, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}), &d));
  EXPECT_EQ(d.wheel_speed_kmh.v, 1.0);  // 0x0100 / 256
}

TEST(EcuJ1939, Eec2KnownBytes) {
  // 40 % / 0.4 = 100 = 0x64 in byte 2.
  expectBytes(encode(Eec2{valid(40)}), {0xFF, 0x64, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF});
  Eec2 d;
  ASSERT_TRUE(decode(frame(0x0CF00300u, {0xFF, 0xFA, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}), &d));
  EXPECT_EQ(d.accelerator_pedal_pct.v, 100.0);  // 250 x 0.4
}

TEST(EcuJ1939, Eec3KnownBytes) {
  // Identifier: priority 6 << 26 = 0x18000000 | PGN 0xFEDF << 8 | engine 0x00 = 0x18FEDF00.
  EXPECT_EQ(kPgnEec3, 0xFEDFu);
  EXPECT_EQ(kIdEec3, 0x18FEDF00u);
  // Nominal friction 12 % + 125 = 137 = 0x89 in byte 1; the rest not available.
  const CanFrame f = encode(Eec3{valid(12)});
  EXPECT_EQ(f.id, 0x18FEDF00u);
  expectBytes(f, {0x89, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF});
  Eec3 d;
  ASSERT_TRUE(decode(frame(0x18FEDF00u, {0x64, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}), &d));
  EXPECT_EQ(d.nominal_friction_pct.v, -25.0);  // 0x64 = 100 - 125
  EXPECT_TRUE(d.nominal_friction_pct.valid());
  ASSERT_TRUE(decode(frame(0x18FEDF00u, {0xFE, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}), &d));
  EXPECT_EQ(d.nominal_friction_pct.status, Status::Error);
  expectBytes(encode(Eec3{}), {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF});  // not available
  // EEC1 bytes under the EEC3 decoder: wrong PGN.
  EXPECT_FALSE(decode(encode(Eec1{valid(0), valid(0), valid(1000)}), &d));
  EXPECT_FALSE(d.nominal_friction_pct.valid());
}

TEST(EcuJ1939, NotAvailableAndErrorIndicators) {
  // Encoding: not available = all ones, error = 0xFE / 0xFE00 (low byte 0x00, high 0xFE).
  expectBytes(encode(Eec1{Value{}, Value{0, Status::Error}, Value{0, Status::Error}}),
              {0xFF, 0xFF, 0xFE, 0x00, 0xFE, 0xFF, 0xFF, 0xFF});
  Ccvs1 c;  // everything not available
  expectBytes(encode(c), {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF});

  // Decoding the ranges of J1939-71 5.1.4.
  EXPECT_EQ(decodeByte(0xFA, 1, -125).status, Status::Valid);
  EXPECT_EQ(decodeByte(0xFB, 1, -125).status, Status::Special);
  EXPECT_EQ(decodeByte(0xFD, 1, -125).status, Status::Special);
  EXPECT_EQ(decodeByte(0xFE, 1, -125).status, Status::Error);
  EXPECT_EQ(decodeByte(0xFF, 1, -125).status, Status::NotAvailable);
  EXPECT_EQ(decodeWord(0xFAFF, 0.125, 0).status, Status::Valid);
  EXPECT_EQ(decodeWord(0xFB00, 0.125, 0).status, Status::Special);
  EXPECT_EQ(decodeWord(0xFDFF, 0.125, 0).status, Status::Special);
  EXPECT_EQ(decodeWord(0xFE00, 0.125, 0).status, Status::Error);
  EXPECT_EQ(decodeWord(0xFEFF, 0.125, 0).status, Status::Error);
  EXPECT_EQ(decodeWord(0xFF00, 0.125, 0).status, Status::NotAvailable);
  EXPECT_EQ(decodeWord(0xFFFF, 0.125, 0).status, Status::NotAvailable);
  EXPECT_EQ(decodeWord(0xFFFF, 0.125, 0).v, 0.0);

  Eec1 d;
  ASSERT_TRUE(decode(frame(0x0CF00400u, {0xFF, 0xFF, 0xFE, 0x34, 0xFE, 0xFF, 0xFF, 0xFF}), &d));
  EXPECT_EQ(d.driver_demand_torque_pct.status, Status::NotAvailable);
  EXPECT_EQ(d.actual_torque_pct.status, Status::Error);
  EXPECT_EQ(d.engine_speed_rpm.status, Status::Error);  // 0xFE34: error range
}

TEST(EcuJ1939, WrongOrMissingFrameIsNotAvailable) {
  Eec1 d;
  CanFrame never;  // never received: dlc 0
  EXPECT_FALSE(decode(never, &d));
  EXPECT_EQ(d.engine_speed_rpm.status, Status::NotAvailable);
  // ETC2 bytes under the EEC1 decoder: wrong PGN.
  EXPECT_FALSE(decode(encode(Etc2{gear(3), gear(3)}), &d));
  CanFrame shortf = encode(Eec1{valid(0), valid(0), valid(1000)});
  shortf.dlc = 5;
  EXPECT_FALSE(decode(shortf, &d));
  EXPECT_FALSE(d.engine_speed_rpm.valid());
}

TEST(EcuJ1939, RoundTripsWithinHalfACount) {
  // Random values in each valid range come back within half a resolution step (rounding).
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> rpm(0, 8031.875), pct(-125, 125), kmh(0, 250.99),
      pedal(0, 100);
  for (int i = 0; i < 2000; ++i) {
    const double n = rpm(rng), t = pct(rng), dd = pct(rng), v = kmh(rng), a = pedal(rng);
    Eec1 e;
    ASSERT_TRUE(decode(encode(Eec1{valid(dd), valid(t), valid(n)}), &e));
    EXPECT_NEAR(e.engine_speed_rpm.v, n, 0.0625 + 1e-9);
    EXPECT_NEAR(e.actual_torque_pct.v, t, 0.5 + 1e-9);
    EXPECT_NEAR(e.driver_demand_torque_pct.v, dd, 0.5 + 1e-9);
    Ccvs1 c;
    c.wheel_speed_kmh = valid(v);
    Ccvs1 cd;
    ASSERT_TRUE(decode(encode(c), &cd));
    EXPECT_NEAR(cd.wheel_speed_kmh.v, v, 0.5 / 256 + 1e-12);
    Eec2 p;
    ASSERT_TRUE(decode(encode(Eec2{valid(a)}), &p));
    EXPECT_NEAR(p.accelerator_pedal_pct.v, a, 0.2 + 1e-9);
    Eec3 e3;
    ASSERT_TRUE(decode(encode(Eec3{valid(t)}), &e3));
    EXPECT_NEAR(e3.nominal_friction_pct.v, t, 0.5 + 1e-9);
  }
  for (int g = -125; g <= 125; ++g) {  // gears: exact, the whole range
    Etc2 d;
    ASSERT_TRUE(decode(encode(Etc2{gear(g), gear(-g)}), &d));
    EXPECT_EQ(d.selected.gear, g);
    EXPECT_EQ(d.current.gear, -g);
  }
  for (int s = 0; s < 4; ++s) {  // two-bit switches
    Ccvs1 c, d;
    c.brake = static_cast<Switch>(s);
    c.parking_brake = static_cast<Switch>(3 - s);
    ASSERT_TRUE(decode(encode(c), &d));
    EXPECT_EQ(d.brake, c.brake);
    EXPECT_EQ(d.parking_brake, c.parking_brake);
  }
}

}  // namespace
}  // namespace gs::j1939
