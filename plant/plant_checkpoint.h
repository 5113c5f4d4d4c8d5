// The plant's state on disk, so that a rov_plant killed and started again with its same command
// line continues the run where it was (sim time, pose, velocity, thruster lag) instead of
// starting a new one at t = 0 at the origin.
//
// rov_plant writes it while it runs and removes it when it stops cleanly: a file that is there
// at start-up means the last run of this domain and vehicle did not end, and is resumed unless
// it is older than restart.resume_within_s or --fresh is given (plant/main.cpp).
//
// The file is text, one `key values…` line each, each number as the shortest text that reads
// back as the same double (so a resumed run continues bit for bit), ending with `end`; it is
// written to PATH.tmp and renamed over PATH, so a reader sees a whole old file or a whole new
// one, never half of one.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "plant/plant_simulator.h"

namespace rovsim {

struct PlantCheckpoint {
  int domain_id = 0;
  std::uint32_t vehicle_id = 0;
  std::uint64_t state_seq = 0;  // seq of the last rovsim/state published
  double command_scale = 1.0;   // the thrust command's allocation scale then
  PlantSnapshot state;
};

// Throws std::runtime_error naming the path if it cannot be written.
void write_plant_checkpoint(const std::string& path, const PlantCheckpoint& checkpoint);

// std::nullopt if there is no file at `path`; throws std::runtime_error naming the path and
// the line if it is there but not a whole, valid checkpoint.
std::optional<PlantCheckpoint> read_plant_checkpoint(const std::string& path);

// Keeps a running plant's checkpoint: written at most once every `every_s` (seconds on the
// caller's clock), removed at a clean stop. Its two files (PATH and PATH.tmp) stay open: each
// write goes over PATH.tmp, and the two swap names in one step (renameat2 RENAME_EXCHANGE), so
// a reader still sees a whole old file or a whole new one. Opening a new file and renaming it
// over the old one (write_plant_checkpoint) made and freed a file each time: 12 % of a
// composed fleet's CPU at 50 checkpoints a second per vehicle (perf, issue 32).
class PlantCheckpointKeeper {
 public:
  PlantCheckpointKeeper(std::string path, double every_s)
      : path_(std::move(path)), every_s_(every_s) {}
  ~PlantCheckpointKeeper();
  PlantCheckpointKeeper(const PlantCheckpointKeeper&) = delete;
  PlantCheckpointKeeper& operator=(const PlantCheckpointKeeper&) = delete;
  // Writes `checkpoint` if every_s has passed since the last write; true if it wrote.
  bool maybe_write(const PlantCheckpoint& checkpoint, double now);
  // Whether maybe_write() at `now` would write.
  bool due(double now) const { return writes_ == 0 || now - last_ >= every_s_; }
  // The run ended cleanly: the next start is a new run.
  void remove();
  const std::string& path() const { return path_; }
  std::uint64_t writes() const { return writes_; }

 private:
  void write(const PlantCheckpoint& checkpoint);
  void close_files();

  std::string path_;
  double every_s_;
  int dir_fd_ = -1;                             // PATH's folder, once written
  std::string name_, tmp_name_;                 // the two files' names in it
  int live_fd_ = -1;                            // the file named PATH, once written
  int spare_fd_ = -1;                           // the file named PATH.tmp, written next
  std::size_t live_size_ = 0, spare_size_ = 0;  // [bytes] what each holds
  double last_ = 0.0;
  std::uint64_t writes_ = 0;
};

// The default path for a domain and vehicle: $TMPDIR/rovsim/plant-domain<D>-vehicle<V>.checkpoint,
// or /dev/shm (tmpfs) instead of $TMPDIR when it is not set, or /tmp without /dev/shm.
std::string default_plant_checkpoint_path(int domain_id, std::uint32_t vehicle_id);

}  // namespace rovsim
