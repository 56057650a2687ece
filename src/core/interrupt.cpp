#include "core/interrupt.hpp"

#include <csignal>

namespace vdsim {

namespace {
std::atomic<bool> g_flag{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_interrupt_signal(int sig) {
  g_flag.store(true);
  std::signal(sig, SIG_DFL);  // a second Ctrl-C ends the process at once
}
}  // namespace

const std::atomic<bool>& interrupt_flag() {
  return g_flag;
}
void request_interrupt() {
  g_flag.store(true);
}
void clear_interrupt() {
  g_flag.store(false);
}

void throw_if_interrupted(const std::string& what) {
  if (interrupt_requested()) throw Interrupted("interrupted while " + what);
}

InterruptHandler::InterruptHandler()
    : old_int_(std::signal(SIGINT, on_interrupt_signal)),
      old_term_(std::signal(SIGTERM, on_interrupt_signal)) {}

InterruptHandler::~InterruptHandler() {
  std::signal(SIGINT, old_int_ == SIG_ERR ? SIG_DFL : old_int_);
  std::signal(SIGTERM, old_term_ == SIG_ERR ? SIG_DFL : old_term_);
}

}  // namespace vdsim
