// The DDS writers of this process and the readers each has matched, as the writer sees them.
//
// A match has two sides, and Fast DDS takes them apart: the reader matches the writer when the
// writer's announcement reaches it, the writer matches the reader when the reader's does. A
// best-effort writer delivers only to the readers it has matched, so a recorder whose reader
// saw the writer first, and told the lockstep plant it was ready, could lose that writer's
// first sample (a composed run's disturbance record lacked its first row in about one run of
// 25). In one process (rov_sim) a recorder therefore counts a writer as matched only once that
// writer has matched it back (TopicReader::matched_both_ways()). A writer of another process
// is not listed here: its side cannot be seen, and a reliable transient-local reader (what a
// recorder is there) gets what it missed from the writer's history anyway.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <set>

#include <fastdds/rtps/common/InstanceHandle.h>

namespace rovsim {

class LocalWriters {
 public:
  using Handle = eprosima::fastrtps::rtps::InstanceHandle_t;

  static LocalWriters& instance();

  void add_writer(const Handle& writer);
  void remove_writer(const Handle& writer);
  // The writer matched (matched = true) or lost (false) `reader`.
  void writer_matched(const Handle& writer, const Handle& reader, bool matched);
  // nullopt: `writer` is not of this process; else whether it has matched `reader`.
  std::optional<bool> has_matched(const Handle& writer, const Handle& reader) const;

 private:
  mutable std::mutex mutex_;
  std::map<Handle, std::set<Handle>> readers_of_;
};

}  // namespace rovsim
