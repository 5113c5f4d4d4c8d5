// YAML configuration reading with errors that name the file, the key and the problem.
//
// Every process loads its one YAML file into a plain `…Config` struct whose members carry the
// defaults. Reading a key marks it as known; `reject_unknown_keys()` at the end turns a typo into
// an error instead of a silently ignored setting.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/rate_limits.h"
#include "common/types.h"

namespace rovsim {

// What `main` prints (one line) before exiting with kConfigErrorExitCode.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr int kConfigErrorExitCode = 2;

class ConfigNode {
 public:
  // Loads and parses a file; throws ConfigError if it is missing, a directory or not valid YAML.
  static ConfigNode load_file(const std::string& path);
  // For tests and generated configs: parses YAML text as if it came from `file_label`.
  static ConfigNode from_string(const std::string& yaml, const std::string& file_label);

  bool has(const std::string& key) const;

  // Typed reads: an absent key gives the default; a present key of the wrong type throws.
  double get(const std::string& key, double default_value) const;
  int get(const std::string& key, int default_value) const;
  bool get(const std::string& key, bool default_value) const;
  std::string get(const std::string& key, const std::string& default_value) const;
  std::string get(const std::string& key, const char* default_value) const;
  Vector3d get(const std::string& key, const Vector3d& default_value) const;
  Vector6d get(const std::string& key, const Vector6d& default_value) const;

  // Reads with a range check.
  double get_positive(const std::string& key, double default_value) const;      // > 0
  double get_non_negative(const std::string& key, double default_value) const;  // >= 0
  double get_in_range(const std::string& key, double default_value, double lo, double hi) const;
  // A rate [Hz] in (0, max_hz]: max_hz is what the process can honour (common/rate_limits.h).
  double get_rate_hz(const std::string& key, double default_value, double max_hz) const;
  Vector6d get_non_negative(const std::string& key, const Vector6d& default_value) const;
  // A string that must be one of `choices`.
  std::string get_choice(const std::string& key, const std::string& default_value,
                         const std::vector<std::string>& choices) const;

  // A nested map (empty if absent). Its keys are checked by the root's reject_unknown_keys.
  ConfigNode section(const std::string& key) const;
  // A list of maps, e.g. `thrusters: [{position: …}, …]`.
  std::vector<ConfigNode> list(const std::string& key) const;
  // A list of strings, e.g. `initial_peers: ["169.254.77.1"]` (empty if absent).
  std::vector<std::string> get_strings(const std::string& key) const;

  // A path given in this file, resolved relative to the file's folder.
  std::string resolve_path(const std::string& key, const std::string& default_value) const;

  // Throws ConfigError naming every key in the file that nothing read.
  void reject_unknown_keys() const;

  // Throws "FILE: key 'a.b': WHAT". For checks that span several keys.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  const std::string& file() const { return shared_->file; }

 private:
  enum class Use { kValue, kSection };
  struct Shared {
    std::string file;
    YAML::Node root;
    std::map<std::string, Use> used;
  };
  ConfigNode(std::shared_ptr<Shared> shared, YAML::Node node, std::string path);

  std::string key_path(const std::string& key) const;
  YAML::Node child(const std::string& key, Use use) const;
  template <typename T>
  T scalar(const std::string& key, const T& default_value, const char* type_name) const;
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const std::string& key,
                                     const Eigen::Matrix<double, N, 1>& default_value) const;
  void collect_unknown(const YAML::Node& node, const std::string& path,
                       std::vector<std::string>& unknown) const;

  std::shared_ptr<Shared> shared_;
  YAML::Node node_;
  std::string path_;  // "" at the root, "a.b" or "a[2]" below
};

}  // namespace rovsim
