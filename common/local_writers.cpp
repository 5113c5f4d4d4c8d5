#include "common/local_writers.h"

namespace rovsim {

LocalWriters& LocalWriters::instance() {
  static LocalWriters writers;
  return writers;
}

void LocalWriters::add_writer(const Handle& writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  readers_of_[writer];
}

void LocalWriters::remove_writer(const Handle& writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  readers_of_.erase(writer);
}

void LocalWriters::writer_matched(const Handle& writer, const Handle& reader, bool matched) {
  std::lock_guard<std::mutex> lock(mutex_);
  // A match may come inside create_datawriter(), before add_writer().
  std::set<Handle>& readers = readers_of_[writer];
  if (matched) {
    readers.insert(reader);
  } else {
    readers.erase(reader);
  }
}

std::optional<bool> LocalWriters::has_matched(const Handle& writer, const Handle& reader) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = readers_of_.find(writer);
  if (it == readers_of_.end()) return std::nullopt;
  return it->second.count(reader) > 0;
}

}  // namespace rovsim
