// One-line log messages on stderr, prefixed with the process name: "[rov_plant] …".
#pragma once

#include <string>

namespace rovsim {

void set_log_name(const std::string& name);
void log_line(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace rovsim
