#pragma once
// The one terminal progress bar (stderr, redrawn in place): `frac` done in [0, 1], estimated
// seconds left (negative: not known yet, shown as "--" rather than a made-up 0), and a short detail ("12/40 runs", "frame 300/750  31.0 fps"). Callers draw it
// only when stderr is a terminal; clearProgress() wipes the line when the job is done.
#include <algorithm>
#include <cstdio>

namespace gs {

inline void drawProgress(double frac, double eta_s, const char* detail) {
  constexpr int kWidth = 40;
  const int filled = static_cast<int>(std::clamp(frac, 0.0, 1.0) * kWidth);
  char eta[32];
  if (eta_s >= 0) std::snprintf(eta, sizeof eta, "%6.1f s", eta_s);
  else std::snprintf(eta, sizeof eta, "    -- s");
  std::fprintf(stderr, "\r[%.*s%*s] %3.0f%%  %s  ETA %s", filled,
               "########################################", kWidth - filled, "", 100 * frac, detail, eta);
  std::fflush(stderr);
}

inline void clearProgress() {
  std::fprintf(stderr, "\r%*s\r", 100, "");
  std::fflush(stderr);
}

}  // namespace gs
