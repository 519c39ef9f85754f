#pragma once
// SIGTERM as a request to stop: while a SigtermStop exists, SIGTERM sets a flag instead of
// ending the process, and interrupts the system call in progress (poll, read; no SA_RESTART).
// The batch (experiment/batch.hpp) checks the flag between waits: a scheduler's time limit or
// cancel (Slurm sends SIGTERM, then SIGKILL after its KillWait) ends a shard with a row for
// every run instead of none for the runs it was in. One at a time; the owner must be the only
// thread that cares (the batch is single-threaded).

#include <signal.h>

namespace aerowrench::experiment {

class SigtermStop {
 public:
  SigtermStop();   // clears the flag, installs the handler
  ~SigtermStop();  // restores the previous action
  SigtermStop(const SigtermStop&) = delete;
  SigtermStop& operator=(const SigtermStop&) = delete;

  // Whether SIGTERM arrived since construction.
  static bool requested();

 private:
  struct sigaction previous_ {};
};

}  // namespace aerowrench::experiment
