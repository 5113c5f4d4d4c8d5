// Fast DDS data-sharing leaves files in /dev/shm when a process dies without closing its
// endpoints (kill -9, a crash): one fast_datasharing_<GUID> file per writer (its pool of about
// 1025 samples) and per reader (its notification). Fast DDS 2.9 never removes them, and
// `fastdds shm clean` knows only the SHM transport's fastrtps_* files.
//
// A file is stale when no live process maps it: its creator maps it for its whole life and
// every peer that uses it maps it too. One that is mapped is never touched: an unlinked pool
// or notification would make every endpoint that matches it later receive nothing.
#pragma once

#include <string>
#include <vector>

namespace rovsim {

constexpr const char* kDataSharingDir = "/dev/shm";
constexpr const char* kDataSharingPrefix = "fast_datasharing_";

// Removes this user's data-sharing files in `dir` that no process maps, created at least
// min_age_s ago (a file is mapped a moment after it is created) and, if created_after_s > 0,
// created after that time [s since the epoch]. Returns the names removed.
std::vector<std::string> remove_stale_datasharing_files(double min_age_s,
                                                        double created_after_s = 0.0,
                                                        const std::string& dir = kDataSharingDir);

// Every file under `dir` that some process maps, from /proc/*/maps (processes of other users
// are not readable and count as mapping nothing).
std::vector<std::string> mapped_files_under(const std::string& dir);

}  // namespace rovsim
