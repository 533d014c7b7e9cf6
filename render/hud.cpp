#include "render/hud.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/cues.h"

namespace gs::render {

std::string gearName(int gear) {
  if (gear == 0) return "N";
  return (gear > 0 ? "F" : "R") + std::to_string(std::abs(gear));
}

HudData hudData(const Signals& s, const double slip[kWheels], const std::string& title) {
  HudData h;
  h.t_s = s.t_s;
  h.speed_kmh = s.vehicle_speed_kmh;
  h.throttle_pct = s.in.throttle_pct;
  h.engine_rpm = s.engine_speed_rpm;
  h.pressure_high_bar = s.hyd.pressure_high_bar;
  h.front_torque_Nm = s.hyd.front_torque_actual_Nm;
  h.rear_torque_Nm = s.sprocket_torque_left_Nm + s.sprocket_torque_right_Nm;
  h.blade_force_N = s.in.blade_force_N;
  h.gear = s.in.gear;
  h.gear_engaged = s.gear_engaged;
  h.shifting = s.shifting;
  h.mode = static_cast<int>(s.in.mode);
  h.awd_button = s.in.awd;
  h.awd_active = s.hyd.awd_active;
  h.diff_lock = s.hyd.diff_lock;
  for (int w = 0; w < kWheels; ++w) h.slip[w] = slip[w];
  h.title = title;
  return h;
}

namespace {

const char* modeName(int m) {
  static const char* names[] = {"park", "work", "travel"};
  return (m >= 0 && m < 3) ? names[m] : "?";
}

// Plan view of the machine, front to the right: the four tandem wheels, then the two front
// wheels; each box shows its slip in % on its slip colour. Sizes follow the font, because
// mjr_label draws nothing when its text does not fit the box.
void drawSlipMap(const mjrContext* con, mjrRect vp, const HudData& h) {
  const int ch = con->charHeight, gap = std::max(2, ch / 4);
  const int bw = 3 * ch, bh = ch + ch / 2;
  const int x0 = vp.left + gap, y0 = vp.bottom + gap;
  const int panelW = 5 * bw + 2 * gap, panelH = 3 * bh + 3 * gap;
  mjr_rectangle({x0, y0, panelW, panelH}, 0, 0, 0, 0.45f);
  mjr_label({x0, y0 + 2 * bh + 2 * gap, panelW, bh}, mjFONT_NORMAL, "wheel slip", 0, 0, 0, 0, 1, 1, 1, con);
  // columns: rear-back, rear-front, (frame), front; rows: right side (bottom), left side (top)
  const int colX[3] = {x0 + gap, x0 + gap + bw + gap / 2, x0 + panelW - gap - bw};
  const struct {
    int w, col, row;
  } boxes[6] = {{FL, 2, 1}, {FR, 2, 0}, {RL_F, 1, 1}, {RL_B, 0, 1}, {RR_F, 1, 0}, {RR_B, 0, 0}};
  const int lineH = std::max(2, ch / 6);
  mjr_rectangle({colX[1] + bw, y0 + gap + bh + gap / 2 - lineH / 2, colX[2] - colX[1] - bw, lineH}, 0.9f, 0.75f,
                0.1f, 1);
  for (const auto& b : boxes) {
    const Rgb c = slipColour(h.slip[b.w]);
    char txt[16];
    if (std::isfinite(h.slip[b.w])) std::snprintf(txt, sizeof txt, "%.0f%%", std::round(100 * h.slip[b.w]) + 0.0);
    else std::snprintf(txt, sizeof txt, "--");
    mjr_label({colX[b.col], y0 + gap + b.row * (bh + gap / 2 + gap / 2), bw, bh}, mjFONT_NORMAL, txt, c.r, c.g,
              c.b, 0.9f, 0, 0, 0, con);
  }
}

// Horizontal bar with a caption; frac in [0, 1].
void drawBar(const mjrContext* con, mjrRect r, double frac, Rgb c, const char* caption) {
  mjr_rectangle(r, 0, 0, 0, 0.45f);
  const int pad = std::max(1, r.height / 8);
  const int w = int(std::clamp(frac, 0.0, 1.0) * (r.width - 2 * pad));
  if (w > 0) mjr_rectangle({r.left + pad, r.bottom + pad, w, r.height - 2 * pad}, c.r, c.g, c.b, 0.8f);
  mjr_label(r, mjFONT_NORMAL, caption, 0, 0, 0, 0, 1, 1, 1, con);
}

}  // namespace

void drawHud(const mjrContext* con, mjrRect vp, const HudData& h) {
  char values[512];
  const std::string gear = h.shifting && h.gear_engaged != h.gear
                               ? gearName(h.gear_engaged) + " > " + gearName(h.gear)
                               : gearName(h.gear);
  const char* awd = h.awd_active ? (h.diff_lock ? "ACTIVE  lock" : "ACTIVE") : (h.awd_button ? "armed" : "off");
  std::snprintf(values, sizeof values,
                "%.2f s\n%.1f km/h\n%s\n%.0f %%\n%.0f rpm\n%s\n%s\n%.0f bar\n%.2f kN m\n%.2f kN m\n%.1f kN",
                h.t_s, h.speed_kmh, gear.c_str(), h.throttle_pct, h.engine_rpm, awd, modeName(h.mode),
                h.pressure_high_bar, h.front_torque_Nm / 1e3, h.rear_torque_Nm / 1e3, h.blade_force_N / 1e3);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, vp,
              "time\nspeed\ngear\nthrottle\nengine\nAWD\nmode\np high\nT front\nT rear\nblade load", values, con);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, vp, h.title.c_str(), nullptr, con);
  drawSlipMap(con, vp, h);
  const int ch = con->charHeight, gap = std::max(2, ch / 4);
  const int barW = 10 * ch, barH = ch + ch / 2;
  const int bx = vp.left + vp.width - barW - gap;
  char cap[64];
  std::snprintf(cap, sizeof cap, "blade %.0f kN", h.blade_force_N / 1e3);
  drawBar(con, {bx, vp.bottom + gap, barW, barH}, h.blade_force_N / 80e3, {1.0f, 0.45f, 0.1f}, cap);
  std::snprintf(cap, sizeof cap, "throttle %.0f %%", h.throttle_pct);
  drawBar(con, {bx, vp.bottom + 2 * gap + barH, barW, barH}, h.throttle_pct / 100, {0.3f, 0.7f, 1.0f}, cap);
}

}  // namespace gs::render
