#include "plant/plant_checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace rovsim {

namespace {

constexpr const char* kMagic = "rovsim-plant-checkpoint";
constexpr int kVersion = 2;  // 2: the thruster count is a line of its own

// The file's text, built in one buffer: std::to_chars gives the shortest text that reads back
// as the same double (so a resumed run continues bit for bit), at a fraction of the cost of
// printf's %.17g and of an ostringstream. The plant writes 50 a second, for each vehicle.
class CheckpointWriter {
 public:
  CheckpointWriter& text(const char* s) {
    while (*s != '\0' && size_ < sizeof(buffer_)) buffer_[size_++] = *s++;
    return *this;
  }
  template <typename Number>
  CheckpointWriter& number(Number x) {
    const auto result = std::to_chars(buffer_ + size_, buffer_ + sizeof(buffer_), x);
    size_ = static_cast<std::size_t>(result.ptr - buffer_);
    return *this;
  }
  // " v0 v1 …"
  template <typename Vector>
  CheckpointWriter& numbers(const Vector& v) {
    for (int i = 0; i < v.size(); ++i) text(" ").number(v[i]);
    return *this;
  }
  const char* data() const { return buffer_; }
  std::size_t size() const { return size_; }
  void clear() { size_ = 0; }

 private:
  // A checkpoint of 16 thrusters is about 1 kB; a tether adds 6 numbers of at most 24
  // characters per node (501 nodes: 72 kB): one buffer per thread (write_plant_checkpoint),
  // not on its stack.
  static constexpr std::size_t kBytes = 1024 + 6 * 25 * 501;
  char buffer_[kBytes];
  std::size_t size_ = 0;
};

// Writes the whole of `text` to `path` (created or truncated); false on any failure.
bool write_file(const std::string& path, const CheckpointWriter& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  return ::close(fd) == 0 && done == text.size();
}

// The checkpoint's lines as key → values; throws on anything that is not a whole file.
class CheckpointText {
 public:
  CheckpointText(const std::string& path, std::istream& in) : path_(path) {
    std::string line;
    int n = 0;
    bool ended = false;
    while (std::getline(in, line)) {
      ++n;
      std::istringstream words(line);
      std::string key;
      if (!(words >> key)) continue;
      if (key == "end") {
        ended = true;
        break;
      }
      std::vector<std::string> values;
      for (std::string w; words >> w;) values.push_back(w);
      lines_[key] = {n, values};
    }
    if (!ended) fail("it ends before its `end` line (a partial write?)");
    const auto magic = lines_.find(kMagic);
    if (magic == lines_.end() || magic->second.values.size() != 1 ||
        magic->second.values[0] != std::to_string(kVersion)) {
      fail(std::string("it does not start with `") + kMagic + " " + std::to_string(kVersion) + "`");
    }
  }

  // The values of `key`, exactly `count` of them, all finite numbers.
  std::vector<double> get(const std::string& key, std::size_t count) const {
    const auto it = lines_.find(key);
    if (it == lines_.end()) fail("no `" + key + "` line");
    const Line& line = it->second;
    if (line.values.size() != count) {
      fail("line " + std::to_string(line.number) + " (" + key + "): " + std::to_string(count) +
           " values expected, got " + std::to_string(line.values.size()));
    }
    std::vector<double> out;
    for (const std::string& v : line.values) {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !std::isfinite(x)) {
        fail("line " + std::to_string(line.number) + " (" + key + "): '" + v +
             "' is not a finite number");
      }
      out.push_back(x);
    }
    return out;
  }
  double get(const std::string& key) const { return get(key, 1)[0]; }
  bool has(const std::string& key) const { return lines_.count(key) > 0; }

  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("plant checkpoint " + path_ + ": " + why);
  }

 private:
  struct Line {
    int number = 0;
    std::vector<std::string> values;
  };
  std::string path_;
  std::map<std::string, Line> lines_;
};

template <typename Vector>
Vector to_vector(const std::vector<double>& values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  for (int i = 0; i < v.size(); ++i) v[i] = values[i];
  return v;
}

// The checkpoint's text, in this thread's buffer (valid until its next call).
const CheckpointWriter& checkpoint_text(const PlantCheckpoint& c) {
  const PlantSnapshot& s = c.state;
  static thread_local CheckpointWriter text;
  text.clear();
  text.text(kMagic).text(" ").number(kVersion).text("\n");
  text.text("domain ").number(c.domain_id).text("\n");
  text.text("vehicle ").number(c.vehicle_id).text("\n");
  text.text("state_seq ").number(c.state_seq).text("\n");
  text.text("command_scale ").number(c.command_scale).text("\n");
  text.text("time ").number(s.time).text("\n");
  text.text("position").numbers(s.position).text("\n");
  text.text("attitude_wxyz ").number(s.attitude.w()).text(" ").number(s.attitude.x());
  text.text(" ").number(s.attitude.y()).text(" ").number(s.attitude.z()).text("\n");
  text.text("nu").numbers(s.nu).text("\n");
  text.text("thrusters ").number(s.thrust.size()).text("\n");
  text.text("thrust_output").numbers(s.thrust_output).text("\n");
  text.text("thrust").numbers(s.thrust).text("\n");
  if (!s.tether_positions.empty()) {
    // The tether's nodes, x y z each: positions, then velocities.
    text.text("tether_nodes ").number(s.tether_positions.size()).text("\n");
    text.text("tether_positions");
    for (const Vector3d& p : s.tether_positions) text.numbers(p);
    text.text("\ntether_velocities");
    for (const Vector3d& v : s.tether_velocities) text.numbers(v);
    text.text("\n");
  }
  text.text("end\n");
  return text;
}

// Writes the whole of `text` at the start of the open file `fd`, which holds `old_size` bytes,
// and cuts it there if it was longer.
bool rewrite(int fd, const CheckpointWriter& text, std::size_t old_size) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n =
        ::pwrite(fd, text.data() + done, text.size() - done, static_cast<off_t>(done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return text.size() >= old_size || ::ftruncate(fd, static_cast<off_t>(text.size())) == 0;
}

}  // namespace

void write_plant_checkpoint(const std::string& path, const PlantCheckpoint& c) {
  const CheckpointWriter& text = checkpoint_text(c);
  const std::string tmp = path + ".tmp";
  if (!write_file(tmp, text)) {
    // The folder is made at the first write only: a stat per write cost as much as the write.
    std::error_code ignored;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ignored);
    if (!write_file(tmp, text)) {
      throw std::runtime_error("cannot write the plant checkpoint " + tmp);
    }
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + std::strerror(errno));
  }
}

std::optional<PlantCheckpoint> read_plant_checkpoint(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    if (!std::filesystem::exists(path)) return std::nullopt;
    throw std::runtime_error("plant checkpoint " + path + ": cannot be read");
  }
  const CheckpointText text(path, in);
  PlantCheckpoint c;
  c.domain_id = static_cast<int>(text.get("domain"));
  c.vehicle_id = static_cast<std::uint32_t>(text.get("vehicle"));
  c.state_seq = static_cast<std::uint64_t>(text.get("state_seq"));
  c.command_scale = text.get("command_scale");
  c.state.time = text.get("time");
  c.state.position = to_vector<Vector3d>(text.get("position", 3));
  const std::vector<double> q = text.get("attitude_wxyz", 4);
  c.state.attitude = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  c.state.nu = to_vector<Vector6d>(text.get("nu", 6));
  const double thrusters = text.get("thrusters");
  if (!(thrusters >= kMinThrusters && thrusters <= kMaxThrusters) ||
      thrusters != std::floor(thrusters)) {
    text.fail("thrusters is not a count from " + std::to_string(kMinThrusters) + " to " +
              std::to_string(kMaxThrusters));
  }
  const auto count = static_cast<std::size_t>(thrusters);
  c.state.thrust_output = to_vector<ThrustVector>(text.get("thrust_output", count));
  c.state.thrust = to_vector<ThrustVector>(text.get("thrust", count));
  if (text.has("tether_nodes")) {
    const double nodes = text.get("tether_nodes");
    if (!(nodes >= 3 && nodes <= 501) || nodes != std::floor(nodes)) {
      text.fail("tether_nodes is not a count from 3 to 501");
    }
    const auto n = static_cast<std::size_t>(nodes);
    const std::vector<double> x = text.get("tether_positions", 3 * n);
    const std::vector<double> v = text.get("tether_velocities", 3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      c.state.tether_positions.emplace_back(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
      c.state.tether_velocities.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    }
  }
  if (c.state.time < 0.0) text.fail("time is negative");
  if (std::abs(c.state.attitude.norm() - 1.0) > 1e-6)
    text.fail("attitude is not a unit quaternion");
  return c;
}

PlantCheckpointKeeper::~PlantCheckpointKeeper() {
  close_files();
}

void PlantCheckpointKeeper::close_files() {
  for (int* fd : {&live_fd_, &spare_fd_, &dir_fd_}) {
    if (*fd >= 0) ::close(*fd);
    *fd = -1;
  }
}

bool PlantCheckpointKeeper::maybe_write(const PlantCheckpoint& checkpoint, double now) {
  if (writes_ > 0 && now - last_ < every_s_) return false;
  write(checkpoint);
  last_ = now;
  ++writes_;
  return true;
}

void PlantCheckpointKeeper::write(const PlantCheckpoint& checkpoint) {
  const std::filesystem::path path(path_);
  if (dir_fd_ < 0) {
    // The folder is made at the first write only; the names are then looked up in it, not
    // along the whole path.
    std::error_code ignored;
    std::filesystem::create_directories(path.parent_path(), ignored);
    const std::string dir = path.has_parent_path() ? path.parent_path().string() : ".";
    dir_fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir_fd_ < 0) throw std::runtime_error("cannot write the plant checkpoint " + path_);
    name_ = path.filename().string();
    tmp_name_ = name_ + ".tmp";
  }
  if (spare_fd_ < 0) {
    spare_fd_ = ::openat(dir_fd_, tmp_name_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (spare_fd_ < 0)
      throw std::runtime_error("cannot write the plant checkpoint " + path_ + ".tmp");
    spare_size_ = static_cast<std::size_t>(-1);  // an old file's, perhaps: cut it
  }
  const CheckpointWriter& text = checkpoint_text(checkpoint);
  if (!rewrite(spare_fd_, text, spare_size_)) {
    throw std::runtime_error("cannot write the plant checkpoint " + path_ + ".tmp");
  }
  spare_size_ = text.size();
  // The two files swap names: PATH is now the whole new one, PATH.tmp the old one, written
  // over next time. A file system without the exchange (or a PATH removed meanwhile) gets the
  // plain rename, and a new PATH.tmp next time.
  if (live_fd_ >= 0 &&
      ::renameat2(dir_fd_, tmp_name_.c_str(), dir_fd_, name_.c_str(), RENAME_EXCHANGE) == 0) {
    std::swap(live_fd_, spare_fd_);
    std::swap(live_size_, spare_size_);
    return;
  }
  if (::renameat(dir_fd_, tmp_name_.c_str(), dir_fd_, name_.c_str()) != 0) {
    throw std::runtime_error("cannot rename " + path_ + ".tmp to " + path_ + ": " +
                             std::strerror(errno));
  }
  if (live_fd_ >= 0) ::close(live_fd_);
  live_fd_ = spare_fd_;
  live_size_ = spare_size_;
  spare_fd_ = -1;
}

void PlantCheckpointKeeper::remove() {
  close_files();
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
  std::filesystem::remove(path_ + ".tmp", ignored);
}

std::string default_plant_checkpoint_path(int domain_id, std::uint32_t vehicle_id) {
  // /dev/shm is memory (tmpfs): at the default 50 writes a second the real-time plant used
  // 4.3 % of a core with it there against 6.1 % on /tmp (ext4 journals each rename). A
  // checkpoint need only outlive the process, not a reboot.
  const char* tmp = std::getenv("TMPDIR");
  std::error_code error;
  const std::string dir = (tmp != nullptr && *tmp != '\0')                   ? std::string(tmp)
                          : std::filesystem::is_directory("/dev/shm", error) ? "/dev/shm"
                                                                             : "/tmp";
  return dir + "/rovsim/plant-domain" + std::to_string(domain_id) + "-vehicle" +
         std::to_string(vehicle_id) + ".checkpoint";
}

}  // namespace rovsim
