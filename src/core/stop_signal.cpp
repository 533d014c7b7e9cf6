#include "core/stop_signal.h"

#include <csignal>
#include <cstdio>

namespace gs {

namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void onStopSignal(int sig) {
  if (!g_stop) g_stop = sig;
}

}  // namespace

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  // SA_RESTART: a write under way (a video frame into ffmpeg's pipe) is not cut short by EINTR.
  sa.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int stopRequested() { return g_stop; }

void requestStop(int sig) {
  if (!g_stop) g_stop = sig;
}

void clearStop() { g_stop = 0; }

const char* signalName(int sig) {
  if (sig == SIGINT) return "SIGINT";
  if (sig == SIGTERM) return "SIGTERM";
  static char buf[32];
  std::snprintf(buf, sizeof buf, "signal %d", sig);
  return buf;
}

}  // namespace gs
