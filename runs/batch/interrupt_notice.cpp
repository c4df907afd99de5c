#include "runs/batch/interrupt_notice.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace vsgrasp::runs {
namespace {

// two buffers: the handler reads the one `current` names while the other is filled
constexpr std::size_t kCapacity = 2048;
char notices[2][kCapacity];
std::atomic<int> current{0};

void write_text(const char* text) {
  std::size_t left = std::strlen(text);
  while (left > 0) {
    const ssize_t n = ::write(STDERR_FILENO, text, left);
    if (n <= 0) return;
    text += n;
    left -= static_cast<std::size_t>(n);
  }
}

void on_interrupt(int sig) {
  write_text(sig == SIGINT ? "\nvsgrasp: interrupted by SIGINT" : "\nvsgrasp: interrupted by SIGTERM");
  const char* notice = notices[current.load()];
  if (*notice) {
    write_text("; ");
    write_text(notice);
  }
  write_text("\n");
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace

void install_interrupt_notice() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

void set_interrupt_notice(const std::string& text) {
  const int next = 1 - current.load();
  const std::size_t n = std::min(text.size(), kCapacity - 1);
  std::memcpy(notices[next], text.data(), n);
  notices[next][n] = '\0';
  current.store(next);
}

}  // namespace vsgrasp::runs
