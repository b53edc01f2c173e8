#include "runner/bench/interrupt.h"

#include <csignal>

namespace handover::bench {

namespace {

// Only a lock-free atomic may be written from a signal handler; the pool polls it.
volatile std::sig_atomic_t g_stop = 0;

extern "C" void requestStop(int signal) {
  g_stop = signal;
}

}  // namespace

void installStopHandlers() {
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
}

int stopSignal() {
  return g_stop;
}

}  // namespace handover::bench
