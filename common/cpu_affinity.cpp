#include "common/cpu_affinity.h"

#include <sched.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace rovsim {

namespace {

int parse_cpu(const std::string& text, const std::string& whole) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
      text.size() > 4) {
    throw std::invalid_argument("'" + whole + "' is not a CPU list like 0 or 0,2 or 0-3 (at '" +
                                text + "')");
  }
  const int cpu = std::stoi(text);
  if (cpu >= CPU_SETSIZE) {
    throw std::invalid_argument("CPU " + text + " is beyond " + std::to_string(CPU_SETSIZE - 1));
  }
  return cpu;
}

}  // namespace

std::vector<int> parse_cpu_list(const std::string& text) {
  std::vector<int> cpus;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const std::size_t dash = item.find('-');
    if (dash == std::string::npos) {
      cpus.push_back(parse_cpu(item, text));
    } else {
      const int first = parse_cpu(item.substr(0, dash), text);
      const int last = parse_cpu(item.substr(dash + 1), text);
      if (last < first) {
        throw std::invalid_argument("'" + item + "' in '" + text + "' runs backwards");
      }
      for (int cpu = first; cpu <= last; ++cpu) cpus.push_back(cpu);
    }
    start = comma + 1;
  }
  std::sort(cpus.begin(), cpus.end());
  cpus.erase(std::unique(cpus.begin(), cpus.end()), cpus.end());
  return cpus;
}

std::string cpu_list_text(const std::vector<int>& cpus) {
  std::string text;
  for (std::size_t i = 0; i < cpus.size();) {
    std::size_t j = i;
    while (j + 1 < cpus.size() && cpus[j + 1] == cpus[j] + 1) ++j;
    if (!text.empty()) text += ",";
    text += std::to_string(cpus[i]);
    if (j > i) text += "-" + std::to_string(cpus[j]);
    i = j + 1;
  }
  return text;
}

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) {
    throw std::runtime_error(std::string("sched_getaffinity: ") + std::strerror(errno));
  }
  std::vector<int> cpus;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &set)) cpus.push_back(cpu);
  }
  return cpus;
}

void run_on_cpus(const std::vector<int>& cpus) {
  const std::vector<int> allowed = allowed_cpus();
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int cpu : cpus) {
    if (!std::binary_search(allowed.begin(), allowed.end(), cpu)) {
      throw std::invalid_argument("CPU " + std::to_string(cpu) +
                                  " is not one this process may run on (" + cpu_list_text(allowed) +
                                  ")");
    }
    CPU_SET(cpu, &set);
  }
  // Every thread there is now, the caller among them (a signal thread may have started before
  // the config was read); those started later inherit it from their parent.
  std::error_code error;
  std::filesystem::directory_iterator task("/proc/self/task", error), end;
  for (; !error && task != end; task.increment(error)) {
    const pid_t tid = static_cast<pid_t>(std::stol(task->path().filename().string()));
    if (sched_setaffinity(tid, sizeof(set), &set) != 0 && errno != ESRCH) {
      throw std::invalid_argument(std::string("sched_setaffinity: ") + std::strerror(errno));
    }
  }
  if (error) throw std::invalid_argument("/proc/self/task: " + error.message());
}

}  // namespace rovsim
