// The ECU step and the circuit step allocate nothing: every global operator new/delete of this
// test binary is replaced by a counting version (forwarding to malloc/free), and so is malloc
// itself (Eigen allocates with malloc, not new; not under AddressSanitizer, which owns malloc).
// 10 000 ECU steps through every state (the engagement and release states, active, shift,
// direction change, skid, turn, deceleration, creep, fault, off) and 10 000 circuit steps through
// clutch slip, lock and release, relief and cavitation must count zero. The replacements are legal
// C++ / ELF interposition and harmless to the other tests in the same binary; the counter only
// counts while `g_counting` is set.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "ecu_test_util.h"
#include "hydrostatic/circuit.h"
#include "core/params.h"
#include "core/units.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* counted(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* q = std::malloc(n ? n : 1)) return q;
  throw std::bad_alloc();
}
void* countedAligned(std::size_t n, std::align_val_t a) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* q = std::aligned_alloc(al, (n + al - 1) / al * al)) return q;
  throw std::bad_alloc();
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kMallocCounted = false;
#else
constexpr bool kMallocCounted = true;
extern "C" void* __libc_malloc(std::size_t);  // glibc's own, under the interposed name
extern "C" void* malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
#endif

void* operator new(std::size_t n) { return counted(n); }
void* operator new[](std::size_t n) { return counted(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try { return counted(n); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try { return counted(n); } catch (...) { return nullptr; }
}
void* operator new(std::size_t n, std::align_val_t a) { return countedAligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return countedAligned(n, a); }
void operator delete(void* q) noexcept { std::free(q); }
void operator delete[](void* q) noexcept { std::free(q); }
void operator delete(void* q, std::size_t) noexcept { std::free(q); }
void operator delete[](void* q, std::size_t) noexcept { std::free(q); }
void operator delete(void* q, std::align_val_t) noexcept { std::free(q); }
void operator delete[](void* q, std::align_val_t) noexcept { std::free(q); }
void operator delete(void* q, std::size_t, std::align_val_t) noexcept { std::free(q); }
void operator delete[](void* q, std::size_t, std::align_val_t) noexcept { std::free(q); }

namespace gs::ecu {
namespace {

using test::Machine;

TEST(EcuAlloc, CounterSeesAnAllocation) {  // the hook works (a vector must count)
  g_allocations = 0;
  g_counting = true;
  std::vector<double>* v = new std::vector<double>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 2);
}

TEST(EcuAlloc, CounterSeesAMalloc) {  // the malloc hook works (Eigen's path)
  if (!kMallocCounted) GTEST_SKIP() << "malloc belongs to AddressSanitizer here";
  g_allocations = 0;
  g_counting = true;
  void* volatile q = std::malloc(64);
  g_counting = false;
  std::free(q);
  EXPECT_GE(g_allocations.load(), 1);
}

TEST(EcuAlloc, TenThousandStepsAllocateNothing) {
  const EcuParams& p = test::defaultParams();
  // Inputs prepared beforehand (the frames are built by the host, outside the ECU). The motors
  // turn at the synchronous speed (the Machine default) so every engagement completes.
  std::vector<EcuInput> script;
  Machine m;
  auto add = [&](int steps) { for (int i = 0; i < steps; ++i) script.push_back(test::inputs(m)); };
  add(1000);                                       // sync, engage, ramp, active in F3
  m.selected_gear = 4; m.current_gear = 0; add(200);  // shift
  m.current_gear = 4; add(500);
  m.nR_rpm = 1.3 * test::syncRpm(p, m.speed_kmh); add(500);  // skid -> lock
  m.nR_rpm = -1; add(800);                         // skid over
  m.articulation_deg = 25; m.wheel_steer_deg = 10; add(300);  // a turn (geometry in the laws)
  m.articulation_deg = m.wheel_steer_deg = 0;
  m.torque_pct = 5;                                // deceleration in overrun -> release
  for (int i = 0; i < 1000; ++i) { m.speed_kmh = 8 - 0.004 * i; script.push_back(test::inputs(m)); }
  m.selected_gear = -1; m.current_gear = 0; m.speed_kmh = 0.2; add(500);  // direction change
  m.current_gear = -1; m.lever = -1; m.torque_pct = 50; add(1000);
  m.brake = true; add(300);
  m.brake = false; m.mode = Mode::Creep; m.selected_gear = m.current_gear = 0; add(1500);
  m.eec1_present = false; add(200);                // fault
  m.eec1_present = true; m.mode = Mode::Park; add(500);
  m.mode = Mode::WorkTravel; m.selected_gear = m.current_gear = 2; m.lever = 1; add(2000);
  ASSERT_GE(script.size(), 10000u);

  constexpr int kStates = static_cast<int>(AwdState::Release) + 1;
  EcuState s{};
  bool seen[kStates] = {};
  bool locked = false;
  double sum = 0;
  g_allocations = 0;
  g_counting = true;
  for (const EcuInput& in : script) {
    const EcuOutput o = ecuStep(p, s, in, 0.002);
    seen[static_cast<int>(o.state)] = true;
    locked = locked || o.cmd.divider_position == 2;
    sum += o.cmd.pump_cmd;
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0) << "allocations in " << script.size() << " steps";
  for (int st = 0; st < kStates; ++st) EXPECT_TRUE(seen[st]) << toString(static_cast<AwdState>(st));
  EXPECT_TRUE(locked) << "the skid never locked the divider";
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace gs::ecu

namespace gs::hyd {
namespace {

// The circuit step, both layouts: clutches filling onto motors at rest (slip, then lock), the
// pump stroking both ways against wheels held (relief), the clutches released (free rotors), the
// pump destroked fast against turning wheels (cavitation). Its Newton solve uses Eigen with
// fixed-maximum matrices, which must not touch the heap either.
TEST(CircuitAlloc, TenThousandStepsAllocateNothing) {
  ParamSet ps;
  ps.loadDir(std::string(GRADER_SIM_MODELS_DIR) + "/params");
  for (Layout layout : {Layout::SinglePumpDivider, Layout::DualPumpPto}) {
    const Circuit c(layout, CircuitParams::from(ps));
    CircuitState s{};
    DriveCommand cmd;
    CircuitInput in;
    in.dt_s = 0.002;
    in.pump_speed_radps = 2000 * kRadpsPerRpm;
    bool slipped = false, locked = false, relief = false, cavitated = false;
    double sum = 0;
    g_allocations = 0;
    g_counting = true;
    for (int i = 0; i < 5000; ++i) {
      const double t = i * in.dt_s;  // 10 s
      cmd.direction = t < 6 ? 1 : -1;
      cmd.clutch_valve = t < 8;
      const double x = t < 2 ? 0.3 : t < 4 ? 1.0 : t < 6 ? 0.0 : -0.8;
      cmd.pump_current_mA[0] = cmd.pump_current_mA[1] = c.pump().currentForStroke(x);
      cmd.motor_cmd[0] = cmd.motor_cmd[1] = t < 3 ? 1.0 : 0.3;
      in.wheel_speed_radps[0] = t < 2 ? 2.0 : t < 4 ? 0.0 : 3.0;  // held in 2..4 s
      in.wheel_speed_radps[1] = 0.9 * in.wheel_speed_radps[0];
      const CircuitReport r = c.step(s, cmd, in);
      slipped = slipped || (!r.locked[0] && r.clutch_Pa > 0 && cmd.clutch_valve);
      locked = locked || r.locked[0];
      relief = relief || r.relief_flow > 0;
      cavitated = cavitated || r.cavitation_flow > 0;
      sum += r.p_high_Pa;
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << "allocations in 5000 steps, layout " << static_cast<int>(layout);
    EXPECT_TRUE(slipped && locked) << "the clutches must slip and lock";
    EXPECT_TRUE(relief) << "the relief valve must open";
    EXPECT_TRUE(std::isfinite(sum));
    EXPECT_TRUE(cavitated) << "a node must reach the cavitation floor";
  }
}

}  // namespace
}  // namespace gs::hyd
