#include "signals.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <ctime>

namespace placecover::app {

namespace {
std::atomic<int> g_caught{0};
std::atomic<long long> g_caught_ns{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<long long>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

struct sigaction g_previous_int {};
struct sigaction g_previous_term {};

long long monotonicNs() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

// The first signal sets the flag; both signals get their default action back at once, so the
// next one (either of the two) ends the process. A second signal that reaches the handler anyway
// (delivered to another thread at the same time) is raised again with the default action.
void onStopSignal(int sig) {
  const int saved_errno = errno;
  int none = 0;
  const bool first = g_caught.compare_exchange_strong(none, sig);
  if (first) g_caught_ns.store(monotonicNs());
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(SIGINT, &dfl, nullptr);
  ::sigaction(SIGTERM, &dfl, nullptr);
  if (!first) ::raise(sig);
  errno = saved_errno;
}

// Catches @p sig unless it was ignored when the process started (a background job of a shell
// without job control ignores SIGINT: it stays ignored).
void install(int sig, struct sigaction& previous) {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(sig, nullptr, &previous);
  if (previous.sa_handler != SIG_IGN) ::sigaction(sig, &sa, nullptr);
}
}  // namespace

StopOnSignal::StopOnSignal() {
  g_caught.store(0);
  install(SIGINT, g_previous_int);
  install(SIGTERM, g_previous_term);
}

StopOnSignal::~StopOnSignal() {
  ::sigaction(SIGINT, &g_previous_int, nullptr);
  ::sigaction(SIGTERM, &g_previous_term, nullptr);
}

int StopOnSignal::caught() { return g_caught.load(std::memory_order_relaxed); }

std::function<bool()> StopOnSignal::check() {
  return [] { return g_caught.load(std::memory_order_relaxed) != 0; };
}

int StopOnSignal::exitCode() {
  const int sig = caught();
  return sig == 0 ? 0 : 128 + sig;
}

const char* StopOnSignal::name() {
  switch (caught()) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "a signal";
  }
}

double StopOnSignal::secondsSince() {
  if (caught() == 0) return 0.0;
  return 1e-9 * static_cast<double>(monotonicNs() - g_caught_ns.load());
}

std::string StopOnSignal::note() {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "interrupted by %s (stopped after %.2f s)", name(),
                secondsSince());
  return buf;
}

}  // namespace placecover::app
