// Interruption by the user (SIGINT / Ctrl-C, SIGTERM), polled by every long operation.
//
// The CLI installs the handler once (InterruptHandler in main); the handler only sets a flag.
// Long loops (time stepping, studies over speeds, sweeps, profile reading, random-track
// generation, contact tables) poll the flag at least every ~0.1 s of work. A loop that can
// keep partial results stops and returns them marked as interrupted; one that cannot calls
// throw_if_interrupted(), and the CLI turns the Interrupted exception into exit code 130.
// A second signal ends the process at once (the default action is restored by the first).
#pragma once

#include <atomic>
#include <string>

#include "core/errors.hpp"

namespace vdsim {

// Thrown by throw_if_interrupted(); the CLI maps it to exit code 130.
class Interrupted : public Error {
 public:
  using Error::Error;
};

// The process-wide flag (set by the signal handler, or by request_interrupt()).
const std::atomic<bool>& interrupt_flag();
inline bool interrupt_requested() {
  return interrupt_flag().load(std::memory_order_relaxed);
}
void request_interrupt();  // as if a signal came (tests)
void clear_interrupt();

// Throws Interrupted("interrupted while <what>") when the flag is set.
void throw_if_interrupted(const std::string& what);

// Installs the SIGINT / SIGTERM handler for its lifetime (the previous handlers come back).
class InterruptHandler {
 public:
  InterruptHandler();
  ~InterruptHandler();
  InterruptHandler(const InterruptHandler&) = delete;
  InterruptHandler& operator=(const InterruptHandler&) = delete;

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};

}  // namespace vdsim
