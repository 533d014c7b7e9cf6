#include "render/hud.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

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
  h.pitch_deg = s.pitch_deg;
  h.articulation_deg = s.articulation_deg;
  h.wheel_steer_deg = s.wheel_steer_deg;
  h.lean_deg = 0.5 * (s.lean_deg[0] + s.lean_deg[1]);
  for (int w = 0; w < kWheels; ++w) h.slip[w] = slip[w];
  h.title = title;
  return h;
}

std::string fixed(double v, int decimals) {
  const double k = std::pow(10.0, decimals);
  const double r = std::round(v * k) / k + 0.0;  // + 0.0 turns -0 into 0
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, r == 0 ? 0.0 : r);
  return b;
}

namespace {

const char* modeName(int m) {
  static const char* names[] = {"park", "work", "travel", "creep"};
  return (m >= 0 && m < 4) ? names[m] : "?";
}

// Colours: light text on a dark, mostly opaque panel reads on sky, soil and machine alike.
constexpr float kPanel[4] = {0.04f, 0.05f, 0.07f, 0.72f};
constexpr Rgb kLabel{0.72f, 0.82f, 0.95f}, kValue{1.0f, 1.0f, 1.0f}, kWarn{1.0f, 0.55f, 0.2f};

int textWidth(const mjrContext* con, const std::string& t) {
  int w = 0;
  for (unsigned char c : t) w += con->charWidth[c];
  return w;
}

void panel(mjrRect r) { mjr_rectangle(r, kPanel[0], kPanel[1], kPanel[2], kPanel[3]); }

// Text with its left edge at x (mjr_label centres text in its box: a box the text's own width).
void text(const mjrContext* con, int x, int y, int h, const std::string& t, Rgb c) {
  if (t.empty()) return;
  mjr_label({x, y, textWidth(con, t) + 2, h}, mjFONT_NORMAL, t.c_str(), 0, 0, 0, 0, c.r, c.g, c.b, con);
}

struct Line {
  std::string label, value;
};

// A block of label/value lines, its top-left corner at (x, top); returns its width. The value
// column is as wide as `widest` so the panel does not change size as the numbers change.
int drawBlock(const mjrContext* con, int x, int top, const std::vector<Line>& lines, const std::string& widest) {
  const int ch = con->charHeight, lh = ch + ch / 4, pad = ch / 2;
  int labelW = 0;
  for (const Line& l : lines) labelW = std::max(labelW, textWidth(con, l.label));
  const int valueW = textWidth(con, widest);
  const int w = pad + labelW + pad + valueW + pad, h = int(lines.size()) * lh + pad;
  panel({x, top - h, w, h});
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int y = top - pad / 2 - int(i + 1) * lh;
    text(con, x + pad, y, lh, lines[i].label, kLabel);
    text(con, x + 2 * pad + labelW, y, lh, lines[i].value, kValue);
  }
  return w;
}

// Plan view of the machine, front to the right: the four tandem wheels, then the two front
// wheels; each box shows its slip in % on its slip colour. Columns are captioned rear / front
// and rows L / R. Sizes follow the font, because mjr_label draws nothing when its text does
// not fit the box.
void drawSlipMap(const mjrContext* con, mjrRect vp, const HudData& h) {
  const int ch = con->charHeight, gap = std::max(2, ch / 4);
  const int bw = 3 * ch, bh = ch + ch / 2, side = textWidth(con, "L") + 2 * gap;
  const int x0 = vp.left + gap, y0 = vp.bottom + gap;
  const int panelW = side + 5 * bw + 2 * gap, panelH = 4 * bh + 3 * gap;
  panel({x0, y0, panelW, panelH});
  const int bx = x0 + side;  // the boxes' left edge
  // columns: rear-back, rear-front, (frame), front; rows: right side (bottom), left side (top)
  const int colX[3] = {bx + gap, bx + gap + bw + gap / 2, x0 + panelW - gap - bw};
  text(con, x0 + gap, y0 + 3 * bh + 2 * gap, bh, "wheel slip", kValue);
  const int capY = y0 + 2 * bh + 2 * gap;
  const std::string rear = "rear", front = "front";
  text(con, colX[0] + bw + gap / 4 - textWidth(con, rear) / 2, capY, bh, rear, kLabel);
  text(con, colX[2] + bw / 2 - textWidth(con, front) / 2, capY, bh, front, kLabel);
  const int rowY[2] = {y0 + gap, y0 + gap + bh + gap};
  text(con, x0 + gap, rowY[1], bh, "L", kLabel);
  text(con, x0 + gap, rowY[0], bh, "R", kLabel);
  const struct {
    int w, col, row;
  } boxes[6] = {{FL, 2, 1}, {FR, 2, 0}, {RL_F, 1, 1}, {RL_B, 0, 1}, {RR_F, 1, 0}, {RR_B, 0, 0}};
  const int lineH = std::max(2, ch / 6);
  mjr_rectangle({colX[1] + bw, y0 + gap + bh + gap / 2 - lineH / 2, colX[2] - colX[1] - bw, lineH}, 0.9f, 0.75f,
                0.1f, 1);
  for (const auto& b : boxes) {
    const Rgb c = slipColour(h.slip[b.w]);
    const std::string txt = std::isfinite(h.slip[b.w]) ? fixed(100 * h.slip[b.w], 0) + "%" : "--";
    mjr_label({colX[b.col], rowY[b.row], bw, bh}, mjFONT_NORMAL, txt.c_str(), c.r, c.g, c.b, 0.9f, 0, 0, 0, con);
  }
}

// Horizontal bar with a caption; frac in [0, 1].
void drawBar(const mjrContext* con, mjrRect r, double frac, Rgb c, const std::string& caption) {
  panel(r);
  const int pad = std::max(1, r.height / 8);
  const int w = int(std::clamp(frac, 0.0, 1.0) * (r.width - 2 * pad));
  if (w > 0) mjr_rectangle({r.left + pad, r.bottom + pad, w, r.height - 2 * pad}, c.r, c.g, c.b, 0.8f);
  mjr_label(r, mjFONT_NORMAL, caption.c_str(), 0, 0, 0, 0, 1, 1, 1, con);
}

}  // namespace

void drawHud(const mjrContext* con, mjrRect vp, const HudData& h) {
  const std::string gear = h.shifting && h.gear_engaged != h.gear
                               ? gearName(h.gear_engaged) + " > " + gearName(h.gear)
                               : gearName(h.gear);
  const char* awd = h.awd_active ? (h.diff_lock ? "ACTIVE lock" : "ACTIVE") : (h.awd_button ? "armed" : "off");
  const std::vector<Line> machine = {
      {"time", fixed(h.t_s, 2) + " s"},
      {"speed", fixed(h.speed_kmh, 1) + " km/h"},
      {"gear", gear},
      {"engine", fixed(h.engine_rpm, 0) + " rpm"},
      {"mode", modeName(h.mode)},
      {"grade", std::isfinite(h.grade_pct) ? fixed(h.grade_pct, 1) + " %" : "--"},
  };
  const std::vector<Line> drive = {
      {"AWD", awd},
      {"p high", fixed(h.pressure_high_bar, 0) + " bar"},
      {"T front", fixed(h.front_torque_Nm / 1e3, 2) + " kN m"},
      {"T rear", fixed(h.rear_torque_Nm / 1e3, 2) + " kN m"},
      {"pitch", fixed(h.pitch_deg, 1) + " deg"},
      {"artic.", fixed(h.articulation_deg, 1) + " deg"},
      {"steer", fixed(h.wheel_steer_deg, 1) + " deg"},
      {"lean", fixed(h.lean_deg, 1) + " deg"},
  };
  const int ch = con->charHeight, gap = std::max(2, ch / 4);
  const int top = vp.bottom + vp.height - gap;
  const int w1 = drawBlock(con, vp.left + gap, top, machine, "-000.0 km/h");
  drawBlock(con, vp.left + 2 * gap + w1, top, drive, "-00.00 kN m");
  // Title, top right.
  const int tw = textWidth(con, h.title) + ch, th = ch + ch / 2;
  panel({vp.left + vp.width - gap - tw, top - th, tw, th});
  text(con, vp.left + vp.width - gap - tw + ch / 2, top - th, th, h.title, kValue);
  // The run monitor's current event, under the title, in the warning colour.
  if (!h.event.empty()) {
    const std::string ev = "event: " + h.event;
    const int ew = textWidth(con, ev) + ch;
    panel({vp.left + vp.width - gap - ew, top - 2 * th - gap, ew, th});
    text(con, vp.left + vp.width - gap - ew + ch / 2, top - 2 * th - gap, th, ev, kWarn);
  }
  drawSlipMap(con, vp, h);
  const int barW = 10 * ch, barH = ch + ch / 2;
  const int bx = vp.left + vp.width - barW - gap;
  drawBar(con, {bx, vp.bottom + gap, barW, barH}, h.blade_force_N / 80e3, {1.0f, 0.45f, 0.1f},
          "blade " + fixed(h.blade_force_N / 1e3, 0) + " kN");
  drawBar(con, {bx, vp.bottom + 2 * gap + barH, barW, barH}, h.throttle_pct / 100, {0.3f, 0.7f, 1.0f},
          "throttle " + fixed(h.throttle_pct, 0) + " %");
}

}  // namespace gs::render
