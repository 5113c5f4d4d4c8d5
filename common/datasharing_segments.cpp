#include "common/datasharing_segments.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>

namespace rovsim {

std::vector<std::string> mapped_files_under(const std::string& dir) {
  const std::string prefix = dir + "/";
  std::set<std::string> mapped;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", error)) {
    const std::string pid = entry.path().filename().string();
    if (pid.empty() || !std::all_of(pid.begin(), pid.end(), ::isdigit)) continue;
    std::ifstream maps(entry.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      const auto at = line.find(prefix);
      if (at == std::string::npos) continue;
      std::string path = line.substr(at);
      const auto deleted = path.find(" (deleted)");
      if (deleted != std::string::npos) path.resize(deleted);
      mapped.insert(path);
    }
  }
  return {mapped.begin(), mapped.end()};
}

std::vector<std::string> remove_stale_datasharing_files(double min_age_s, double created_after_s,
                                                        const std::string& dir) {
  std::vector<std::string> candidates;
  const double now =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kDataSharingPrefix, 0) != 0) continue;
    struct stat info {};
    if (::stat(entry.path().c_str(), &info) != 0 || info.st_uid != ::getuid()) continue;
    const double created = static_cast<double>(info.st_ctim.tv_sec) + 1e-9 * info.st_ctim.tv_nsec;
    if (now - created < min_age_s || (created_after_s > 0.0 && created < created_after_s)) {
      continue;
    }
    candidates.push_back(entry.path().string());
  }
  std::vector<std::string> removed;
  if (candidates.empty()) return removed;
  const std::vector<std::string> mapped = mapped_files_under(dir);
  for (const std::string& path : candidates) {
    if (std::binary_search(mapped.begin(), mapped.end(), path)) continue;
    if (std::filesystem::remove(path, error)) {
      removed.push_back(std::filesystem::path(path).filename().string());
    }
  }
  return removed;
}

}  // namespace rovsim
