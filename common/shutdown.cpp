#include "common/shutdown.h"

#include <pthread.h>
#include <csignal>

namespace rovsim {

ShutdownSignal& ShutdownSignal::instance() {
  static ShutdownSignal signal;
  return signal;
}

ShutdownSignal& ShutdownSignal::install() {
  ShutdownSignal& self = instance();
  static std::once_flag once;
  std::call_once(once, [&self] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set, &self]() {
      int received = 0;
      sigwait(&set, &received);
      self.request();
    }).detach();
  });
  return self;
}

void ShutdownSignal::request() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    requested_ = true;
  }
  cv_.notify_all();
}

bool ShutdownSignal::wait_until(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_until(lock, deadline, [this] { return requested_.load(); });
}

}  // namespace rovsim
