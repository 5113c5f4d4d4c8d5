// check_sensor_record — an independent check of a recorded run with sensors (issue 21): from the
// monitor's CSVs alone (state.csv, dvl.csv, depth.csv, ahrs.csv, usbl.csv, nav_state.csv) and
// the σ written in sensors.yaml, read with yaml-cpp here and not through rovsim's own config or
// sensor code, it measures each sensor's error against the true state at the time the sample
// measured, and the navigation filter's error against the true state.
//
//   check_sensor_record CSV_DIR SENSORS_YAML [--tolerance 0.15]
//
// Per channel: the measured σ = standard deviation of (measurement − truth) over the valid
// samples (the mean removed: a bias walk's slow part is not white noise), against the YAML σ
// made effective for quantisation: √(σ² + q²/12); the USBL's per-fix σ is
// √(floor² + (k ρ)²) with ρ the recorded slant range, so its check is on the error divided by it
// (measured ratio against √(1 + q²/(12 σ²))). Passes (exit 0) if every channel's measured σ is
// within the tolerance (default 15 %) of its expected σ; prints one line per channel and the
// navigation RMS error (position, heading, velocity). Exit 1 on a failed channel, 2 on bad input.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace {

constexpr double kDegToRad = M_PI / 180.0;

struct Table {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<double>> rows;
  double get(std::size_t row, const std::string& name) const {
    const auto it = column.find(name);
    if (it == column.end()) throw std::runtime_error("no column " + name);
    return rows[row][it->second];
  }
};

Table read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Table t;
  std::string line;
  std::getline(in, line);
  {
    std::istringstream h(line);
    std::string name;
    for (std::size_t i = 0; std::getline(h, name, ','); ++i) t.column[name] = i;
  }
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream r(line);
    std::string cell;
    while (std::getline(r, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      row.push_back(end == cell.c_str() ? NAN : v);  // text cells (law names) are not read here
    }
    t.rows.push_back(row);
  }
  return t;
}

// Truth rows by sim time in ns (sensors measure at the sim time of a state).
std::map<long long, std::size_t> index_by_time(const Table& t, const std::string& column) {
  std::map<long long, std::size_t> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    out[std::llround(t.get(i, column) * 1e9)] = i;
  }
  return out;
}

struct Stats {
  double sum = 0.0, sum_sq = 0.0;
  std::size_t n = 0;
  void add(double e) {
    sum += e;
    sum_sq += e * e;
    ++n;
  }
  double sigma() const {
    if (n < 2) return NAN;
    const double mean = sum / n;
    return std::sqrt(std::max(0.0, (sum_sq - n * mean * mean) / (n - 1)));
  }
};

double wrap(double a) {
  return std::remainder(a, 2.0 * M_PI);
}

double yaml_number(const YAML::Node& root, const std::vector<std::string>& path, double fallback) {
  YAML::Node n = YAML::Clone(root);
  for (const std::string& key : path) {
    if (!n[key]) return fallback;
    n = n[key];
  }
  return n.as<double>();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: check_sensor_record CSV_DIR SENSORS_YAML [--tolerance F]\n");
    return 2;
  }
  const std::string dir = argv[1];
  double tolerance = 0.15;
  if (argc == 5 && std::string(argv[3]) == "--tolerance") tolerance = std::stod(argv[4]);
  try {
    const YAML::Node yaml = YAML::LoadFile(argv[2]);
    // The YAML's σ, with the sensor models' documented defaults where a key is absent
    // (config/paper-sensed/sensors.yaml writes every one).
    const double dvl_sigma = yaml_number(yaml, {"dvl", "velocity_m_s", "sigma"}, 0.005);
    const double depth_sigma = yaml_number(yaml, {"depth", "depth_m", "sigma"}, 0.015);
    const double depth_q = yaml_number(yaml, {"depth", "depth_m", "quantization"}, 0.002);
    const double att_sigma = yaml_number(yaml, {"ahrs", "attitude_deg", "sigma"}, 0.1) * kDegToRad;
    const double head_sigma = yaml_number(yaml, {"ahrs", "heading_deg", "sigma"}, 1.0) * kDegToRad;
    const double gyro_sigma = yaml_number(yaml, {"ahrs", "gyro_deg_s", "sigma"}, 0.05) * kDegToRad;
    const double usbl_floor = yaml_number(yaml, {"usbl", "sigma_floor_m"}, 0.1);
    const double usbl_k = yaml_number(yaml, {"usbl", "range_fraction"}, 0.01);
    const double usbl_q = yaml_number(yaml, {"usbl", "quantization_m"}, 0.1);

    const Table state = read_csv(dir + "/state.csv");
    const auto truth = index_by_time(state, "sim_time");
    auto truth_row = [&](double t, std::size_t& row) {
      const auto it = truth.find(std::llround(t * 1e9));
      if (it == truth.end()) return false;
      row = it->second;
      return true;
    };

    struct Channel {
      std::string name;
      Stats stats;
      double expected;
      std::string unit;
      double scale;  // for printing
    };
    std::vector<Channel> channels;
    auto channel = [&](const std::string& name, double expected, const std::string& unit,
                       double scale) -> Stats& {
      channels.push_back({name, {}, expected, unit, scale});
      return channels.back().stats;
    };
    channels.reserve(16);

    const Table dvl = read_csv(dir + "/dvl.csv");
    Stats* dvl_axes[3] = {&channel("dvl u", dvl_sigma, "mm/s", 1e3),
                          &channel("dvl v", dvl_sigma, "mm/s", 1e3),
                          &channel("dvl w", dvl_sigma, "mm/s", 1e3)};
    for (std::size_t i = 0; i < dvl.rows.size(); ++i) {
      std::size_t row;
      if (dvl.get(i, "valid") != 1.0 || !truth_row(dvl.get(i, "measurement_time"), row)) continue;
      const char* axes[3] = {"u", "v", "w"};
      for (int k = 0; k < 3; ++k) dvl_axes[k]->add(dvl.get(i, axes[k]) - state.get(row, axes[k]));
    }

    const Table depth = read_csv(dir + "/depth.csv");
    Stats& depth_stats = channel(
        "depth", std::sqrt(depth_sigma * depth_sigma + depth_q * depth_q / 12.0), "mm", 1e3);
    for (std::size_t i = 0; i < depth.rows.size(); ++i) {
      std::size_t row;
      if (depth.get(i, "valid") != 1.0 || !truth_row(depth.get(i, "measurement_time"), row)) {
        continue;
      }
      depth_stats.add(depth.get(i, "depth") - state.get(row, "z"));
    }

    const Table ahrs = read_csv(dir + "/ahrs.csv");
    Stats& roll = channel("ahrs roll", att_sigma, "deg", 1.0 / kDegToRad);
    Stats& pitch = channel("ahrs pitch", att_sigma, "deg", 1.0 / kDegToRad);
    Stats& heading = channel("ahrs heading", head_sigma, "deg", 1.0 / kDegToRad);
    Stats* gyro[3] = {&channel("gyro p", gyro_sigma, "deg/s", 1.0 / kDegToRad),
                      &channel("gyro q", gyro_sigma, "deg/s", 1.0 / kDegToRad),
                      &channel("gyro r", gyro_sigma, "deg/s", 1.0 / kDegToRad)};
    for (std::size_t i = 0; i < ahrs.rows.size(); ++i) {
      std::size_t row;
      if (ahrs.get(i, "valid") != 1.0 || !truth_row(ahrs.get(i, "measurement_time"), row)) continue;
      roll.add(wrap(ahrs.get(i, "phi") - state.get(row, "phi")));
      pitch.add(wrap(ahrs.get(i, "theta") - state.get(row, "theta")));
      heading.add(wrap(ahrs.get(i, "psi") - state.get(row, "psi")));
      const char* axes[3] = {"p", "q", "r"};
      for (int k = 0; k < 3; ++k) gyro[k]->add(ahrs.get(i, axes[k]) - state.get(row, axes[k]));
    }

    // USBL: e / σ(ρ) per axis, against √(1 + q²/(12 σ²)) averaged over the fixes.
    const Table usbl = read_csv(dir + "/usbl.csv");
    Stats& usbl_norm = channel("usbl e/σ(ρ)", 1.0, "", 1.0);
    double q_excess = 0.0;
    std::size_t fixes = 0;
    for (std::size_t i = 0; i < usbl.rows.size(); ++i) {
      std::size_t row;
      if (usbl.get(i, "valid") != 1.0 || !truth_row(usbl.get(i, "measurement_time"), row)) continue;
      const double rho = usbl.get(i, "slant_range");
      const double sigma = std::sqrt(usbl_floor * usbl_floor + usbl_k * rho * usbl_k * rho);
      const char* axes[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        usbl_norm.add((usbl.get(i, axes[k]) - state.get(row, axes[k])) / sigma);
      }
      q_excess += 1.0 + usbl_q * usbl_q / (12.0 * sigma * sigma);
      ++fixes;
    }
    if (fixes > 0) channels.back().expected = std::sqrt(q_excess / fixes);

    int failed = 0;
    std::printf("%-14s %8s %10s %10s %8s  %s\n", "channel", "samples", "measured", "expected",
                "ratio", "unit");
    for (const Channel& c : channels) {
      const double measured = c.stats.sigma();
      const double ratio = measured / c.expected;
      const bool ok = c.stats.n >= 30 && std::abs(ratio - 1.0) <= tolerance;
      failed += !ok;
      std::printf("%-14s %8zu %10.4g %10.4g %8.3f  %s %s\n", c.name.c_str(), c.stats.n,
                  measured * c.scale, c.expected * c.scale, ratio, c.unit.c_str(),
                  ok ? "ok" : "FAIL");
    }

    // Navigation: the estimate against the truth at the same sim time.
    const Table nav = read_csv(dir + "/nav_state.csv");
    double sq_pos = 0.0, sq_psi = 0.0, sq_vel = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < nav.rows.size(); ++i) {
      std::size_t row;
      if (nav.get(i, "initialized") != 1.0 || !truth_row(nav.get(i, "sim_time"), row)) continue;
      for (const char* a : {"x", "y", "z"})
        sq_pos += std::pow(nav.get(i, a) - state.get(row, a), 2);
      for (const char* a : {"u", "v", "w"})
        sq_vel += std::pow(nav.get(i, a) - state.get(row, a), 2);
      sq_psi += std::pow(wrap(nav.get(i, "psi") - state.get(row, "psi")), 2);
      ++n;
    }
    if (n == 0) {
      std::printf("navigation: no estimate matched a state\n");
      return 1;
    }
    std::printf(
        "navigation RMS error over %zu estimates: position %.4f m (3D), heading %.3f deg, "
        "velocity %.4f m/s (3D)\n",
        n, std::sqrt(sq_pos / n), std::sqrt(sq_psi / n) / kDegToRad, std::sqrt(sq_vel / n));
    std::printf("%s: %d of %zu channels outside ±%.0f %% of the YAML σ\n", failed ? "FAIL" : "ok",
                failed, channels.size(), 100.0 * tolerance);
    return failed ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "check_sensor_record: %s\n", e.what());
    return 2;
  }
}
