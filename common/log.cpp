#include "common/log.h"

#include <cstdarg>
#include <cstdio>
#include <mutex>

namespace rovsim {

namespace {
std::string& log_name() {
  static std::string name = "rovsim";
  return name;
}
std::mutex log_mutex;
}  // namespace

void set_log_name(const std::string& name) {
  log_name() = name;
}

void log_line(const char* format, ...) {
  char text[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof(text), format, args);
  va_end(args);
  std::lock_guard<std::mutex> lock(log_mutex);
  std::fprintf(stderr, "[%s] %s\n", log_name().c_str(), text);
  std::fflush(stderr);
}

}  // namespace rovsim
