#include "experiment/sigterm_stop.hpp"

namespace aerowrench::experiment {
namespace {

volatile sig_atomic_t g_sigterm = 0;

void on_sigterm(int) { g_sigterm = 1; }

}  // namespace

SigtermStop::SigtermStop() {
  g_sigterm = 0;
  struct sigaction stop {};
  stop.sa_handler = on_sigterm;
  sigemptyset(&stop.sa_mask);
  stop.sa_flags = 0;  // no SA_RESTART: a wait in progress returns at once
  sigaction(SIGTERM, &stop, &previous_);
}

SigtermStop::~SigtermStop() { sigaction(SIGTERM, &previous_, nullptr); }

bool SigtermStop::requested() { return g_sigterm != 0; }

}  // namespace aerowrench::experiment
