// The seabed in the real loop (issue 29, domains 103-106 and 117): rov_sim in lockstep on
// config/bluerov2-survey (the BlueROV2 Heavy holding 2 m above ridge.asc, with the DVL's beams,
// the altimeter and the navigator's altitude) and on a landing fixture (the controller holding a
// depth below the seabed, so its thrusters drive the hull into it). Everything checked is read
// back from the monitor's CSV record.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/integration/inject_test_support.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const std::string kSurvey = std::string(ROVSIM_SOURCE_DIR) + "/config/bluerov2-survey";
const std::string kLanding = std::string(ROVSIM_SOURCE_DIR) + "/tests/integration/seabed-landing";

void run_sim(const std::string& scenario, const std::string& domain, const std::string& dir,
             double duration_s) {
  ProcessGroup group;
  const int sim =
      group.start(binary("rov_sim"),
                  {"--scenario", scenario, "--domain", domain, "--clock", "lockstep", "--out", dir,
                   "--duration", std::to_string(duration_s), "--timeout", "120", "--fresh"},
                  dir + "/rov_sim.log");
  const ExitStatus status = group.wait(sim, 180.0);
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(dir + "/rov_sim.log");
}

struct Stats {
  int n = 0;
  double sum = 0.0, sum_sq = 0.0, max_abs = 0.0;
  void add(double e) {
    ++n;
    sum += e;
    sum_sq += e * e;
    max_abs = std::max(max_abs, std::abs(e));
  }
  double mean() const { return n ? sum / n : 0.0; }
  double rms() const { return n ? std::sqrt(sum_sq / n) : 0.0; }
};

// The true altitude at each state's sim time (seabed_contact.csv, one row per state).
std::map<long long, double> true_altitude(const CsvTable& contact) {
  std::map<long long, double> out;
  for (std::size_t i = 0; i < contact.rows(); ++i) {
    out[std::llround(contact.number(i, "sim_time") * 1e6)] = contact.number(i, "altitude");
  }
  return out;
}

// Proves the altitude hold, the DVL's beams, the altimeter and the navigator's altitude over the
// survey's seabed, and that the run is deterministic: a 100 s lockstep run (down to 2 m, then the
// first lane east across the 3 m ridge) holds the true altitude within 0.15 m after settling
// (issue 29); every DVL sample has its beams on the seabed, nearly all four, its altitude the
// footprints' (within 0.4 m of the point below, RMS 0.1 m: see below); the altimeter
// reads the nearest echo in its cone (between the cone's edge and the point below);
// nav_state's altitude follows; the hull
// never touches; and a second, 30 s run records the same rows as the first 30 s of the first.
TEST(SeabedTest, SurveyHoldsTheAltitudeAcrossTheRidge) {
  const std::string dir = fresh_dir("seabed_survey");
  const std::string again = fresh_dir("seabed_survey_again");
  run_sim(kSurvey, "103", dir, 100.0);
  const CsvTable contact = CsvTable::read(dir + "/csv/seabed_contact.csv");
  const CsvTable state = CsvTable::read(dir + "/csv/state.csv");
  ASSERT_GT(contact.rows(), 19000u);
  ASSERT_EQ(contact.rows(), state.rows());

  Stats hold;
  double y_min = 1e9, y_max = -1e9;
  int touching = 0;
  for (std::size_t i = 0; i < contact.rows(); ++i) {
    EXPECT_EQ(contact.number(i, "sim_time"), state.number(i, "sim_time"));
    touching += contact.number(i, "on_bottom") != 0.0;
    const double t = contact.number(i, "sim_time");
    if (t < 15.0) continue;  // the descent from 4 m to 2 m (a 7.5 s transition from t = 2 s)
    hold.add(contact.number(i, "altitude") - 2.0);
    y_min = std::min(y_min, state.number(i, "y"));
    y_max = std::max(y_max, state.number(i, "y"));
  }
  std::printf(
      "altitude hold at 2 m, t = 15-100 s, y from %.2f to %.2f m: error mean %+.4f m, RMS "
      "%.4f m, max |e| %.4f m over %d states; %d states touching\n",
      y_min, y_max, hold.mean(), hold.rms(), hold.max_abs, hold.n, touching);
  EXPECT_GT(y_max, 15.0);  // the lane crossed the ridge's crest (y = 10 m) and both flanks
  EXPECT_LT(y_min, 1.0);
  EXPECT_LT(hold.max_abs, 0.15);
  EXPECT_EQ(touching, 0);

  const std::map<long long, double> truth = true_altitude(contact);
  auto truth_at = [&](double t) {
    const auto it = truth.find(std::llround(t * 1e6));
    return it == truth.end() ? std::nan("") : it->second;
  };
  // The DVL: every sample's beams see the seabed (a lost one is a random dropout, 1 % per sample
  // of mean 1 s: ~8 % of them), nearly all four. Its altitude is the beams' footprints' mean
  // depth below it, not the point below: on the ridge's 0.5 flank, with the 10° of roll the
  // BlueROV2 takes while flying sideways there, the footprints shift by 2 m · tan 10° = 0.35 m
  // across the slope, and a 3-beam solution loses the symmetry: up to ~0.3 m from the truth.
  const CsvTable dvl = CsvTable::read(dir + "/csv/dvl.csv");
  Stats dvl_error;
  int dvl_samples = 0, dvl_valid = 0, dvl_four = 0, dvl_unlocked = 0;
  for (std::size_t i = 0; i < dvl.rows(); ++i) {
    const double t = dvl.number(i, "measurement_time");
    if (t < 15.0) continue;
    ++dvl_samples;
    if (dvl.number(i, "valid_beams") < 3.0) ++dvl_unlocked;
    if (dvl.number(i, "valid") == 0.0) continue;
    ++dvl_valid;
    if (dvl.number(i, "valid_beams") == 4.0) ++dvl_four;
    dvl_error.add(dvl.number(i, "altitude") - truth_at(t));
  }
  std::printf(
      "DVL: %d samples after 15 s, %d valid (the rest dropouts), %d of them on 4 beams, %d with "
      "< 3 beams; beams' altitude - truth: mean %+.4f m, RMS %.4f m, max %.4f m\n",
      dvl_samples, dvl_valid, dvl_four, dvl_unlocked, dvl_error.mean(), dvl_error.rms(),
      dvl_error.max_abs);
  EXPECT_GT(dvl_samples, 650);
  EXPECT_GT(dvl_valid, 0.8 * dvl_samples);
  EXPECT_GT(dvl_four, 0.95 * dvl_valid);
  EXPECT_EQ(dvl_unlocked, 0);
  EXPECT_LT(dvl_error.rms(), 0.1);
  EXPECT_LT(dvl_error.max_abs, 0.4);

  // The altimeter's nearest echo in its 30° cone is never farther than the point below (beyond
  // its noise, σ = 0.5 % of the range), and on the ridge's steepest flank (0.515) no nearer than
  // the cone's edge reaches: 1 / (cos 15° + 0.515 sin 15°) = 0.91 of it.
  const CsvTable altimeter = CsvTable::read(dir + "/csv/altimeter.csv");
  Stats altimeter_error;
  double confidence_min = 100.0, ratio_min = 1.0, ratio_max = 0.0;
  for (std::size_t i = 0; i < altimeter.rows(); ++i) {
    const double t = altimeter.number(i, "measurement_time");
    if (t < 15.0 || altimeter.number(i, "valid") == 0.0) continue;
    const double range = altimeter.number(i, "range"), below = truth_at(t);
    altimeter_error.add(range - below);
    ratio_min = std::min(ratio_min, range / below);
    ratio_max = std::max(ratio_max, range / below);
    confidence_min = std::min(confidence_min, altimeter.number(i, "confidence"));
  }
  std::printf(
      "altimeter: %d samples, range - truth below: mean %+.4f m, RMS %.4f m, max %.4f m; "
      "range / truth in [%.4f, %.4f]; confidence >= %.0f %%\n",
      altimeter_error.n, altimeter_error.mean(), altimeter_error.rms(), altimeter_error.max_abs,
      ratio_min, ratio_max, confidence_min);
  EXPECT_GT(altimeter_error.n, 700);
  EXPECT_LT(ratio_max, 1.0 + 4 * 0.005);
  EXPECT_GT(
      ratio_min,
      1.0 / (std::cos(15.0 * M_PI / 180.0) + 0.515 * std::sin(15.0 * M_PI / 180.0)) - 4 * 0.005);
  EXPECT_EQ(confidence_min, 100.0);  // 2 m up, every ray of the cone finds the seabed

  const CsvTable nav = CsvTable::read(dir + "/csv/nav_state.csv");
  Stats nav_error;
  for (std::size_t i = 0; i < nav.rows(); ++i) {
    const double t = nav.number(i, "sim_time");
    if (t < 15.0 || nav.number(i, "altitude_valid") == 0.0) continue;
    nav_error.add(nav.number(i, "altitude") - truth_at(t));
  }
  std::printf("nav_state altitude - truth: %d estimates, mean %+.4f m, RMS %.4f m, max %.4f m\n",
              nav_error.n, nav_error.mean(), nav_error.rms(), nav_error.max_abs);
  EXPECT_GT(nav_error.n, 14000);
  EXPECT_LT(nav_error.rms(), 0.1);  // the DVL's, carried between its samples
  EXPECT_LT(nav_error.max_abs, 0.4);

  run_sim(kSurvey, "104", again, 30.0);
  for (const char* topic : {"state", "seabed_contact", "dvl", "altimeter", "controller_status"}) {
    const std::string a = without_wall_clock(read_file(dir + "/csv/" + topic + ".csv"));
    const std::string b = without_wall_clock(read_file(again + "/csv/" + topic + ".csv"));
    ASSERT_GT(b.size(), 500u) << topic;
    EXPECT_EQ(a.substr(0, b.size()), b) << topic << ": the 30 s run is not the 100 s run's start";
  }
}

// config/bluerov2-survey flown on the navigator's estimate, as a sensed survey flies: the
// shipped files copied beside a link to its vehicle, with two keys changed — controller.yaml
// state_source: estimate (the controller and its altitude hold take rovsim/nav_state: z and
// the estimated altitude), and navigator.yaml prediction: vehicle_model (the shipped
// constant_velocity, tuned for a filter that only runs beside the truth, lags the BlueROV2's
// roll rate so much that the ASM law on it rolls the vehicle to 64° within 10 s).
std::string survey_on_the_estimate(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(dir) / "config";
  const fs::path scenario = root / "bluerov2-survey-estimate";
  fs::create_directories(scenario);
  fs::create_directory_symlink(fs::path(ROVSIM_SOURCE_DIR) / "config/bluerov2-heavy",
                               root / "bluerov2-heavy");
  for (const fs::directory_entry& e : fs::directory_iterator(kSurvey)) {
    fs::copy_file(e.path(), scenario / e.path().filename());
  }
  std::ofstream(scenario / "controller.yaml", std::ios::app) << "state_source: estimate\n";
  std::string navigator = read_file((scenario / "navigator.yaml").string());
  const std::size_t at = navigator.find("\nprediction: constant_velocity");
  if (at == std::string::npos) return "";
  navigator.replace(at, navigator.find('\n', at + 1) - at,
                    "\nprediction: vehicle_model\nvehicle_file: ../bluerov2-heavy/vehicle.yaml");
  std::ofstream(scenario / "navigator.yaml") << navigator;
  return scenario.string();
}

// Proves the altitude hold flies on the estimated altitude in the sensed survey, and holds the
// true altitude within the 0.15 m over the part it flies here: 40 s in lockstep, the
// descent to 2 m and the first lane's start (y = 0 → 1.7 m, the 10 % slope's first metres).
// "On the estimate": from t = 20 s (the lane's move, in which z_d is the seabed's filtered depth
// − H exactly) z_d + 2 is the controller's first-order filter (altitude_hold.filter_s 0.3 s) run
// here over nav_state's z + altitude, state by state (held while the altitude is not valid),
// to 1e-6 m; the same filter over the true seabed below differs from it by centimetres.
TEST(SeabedTest, SurveyHoldsTheAltitudeOnTheEstimate) {
  const std::string dir = fresh_dir("seabed_survey_estimate");
  const std::string scenario = survey_on_the_estimate(dir);
  ASSERT_FALSE(scenario.empty()) << "config/bluerov2-survey/navigator.yaml has no prediction line";
  std::filesystem::create_directories(dir + "/run");
  run_sim(scenario, "117", dir + "/run", 40.0);
  const CsvTable contact = CsvTable::read(dir + "/run/csv/seabed_contact.csv");
  const CsvTable nav = CsvTable::read(dir + "/run/csv/nav_state.csv");
  const CsvTable status = CsvTable::read(dir + "/run/csv/controller_status.csv");
  ASSERT_GT(contact.rows(), 7900u);
  std::map<long long, std::size_t> nav_at, status_at;
  for (std::size_t i = 0; i < nav.rows(); ++i)
    nav_at[std::llround(nav.number(i, "sim_time") * 1e6)] = i;
  for (std::size_t i = 0; i < status.rows(); ++i) {
    status_at[std::llround(status.number(i, "sim_time") * 1e6)] = i;
  }
  constexpr double kTau = 0.3;  // config/bluerov2-survey/controller.yaml altitude_hold.filter_s
  Stats hold;
  std::optional<double> estimate_filter, truth_filter;
  double previous_t = 0.0, worst_estimate = 0.0, worst_truth = 0.0;
  int compared = 0, invalid = 0;
  for (std::size_t i = 0; i < contact.rows(); ++i) {
    const double t = contact.number(i, "sim_time");
    const long long key = std::llround(t * 1e6);
    if (t >= 15.0) hold.add(contact.number(i, "altitude") - 2.0);
    const auto n = nav_at.find(key);
    const auto c = status_at.find(key);
    if (t < 15.0 || n == nav_at.end() || c == status_at.end()) continue;
    ASSERT_EQ(status.text(c->second, "reference"), "altitude") << "t = " << t;
    const double zd = status.number(c->second, "zd");
    const double a = 1.0 - std::exp(-(t - previous_t) / kTau);
    previous_t = t;
    if (!estimate_filter) {  // started on the controller's own value; compared from 20 s on
      estimate_filter = zd + 2.0;
      truth_filter = zd + 2.0;
      continue;
    }
    if (nav.number(n->second, "altitude_valid") != 0.0) {
      const double below = nav.number(n->second, "z") + nav.number(n->second, "altitude");
      *estimate_filter += (below - *estimate_filter) * a;
    } else {
      ++invalid;
    }
    *truth_filter += (contact.number(i, "seabed_depth") - *truth_filter) * a;
    if (t < 20.0) continue;
    ++compared;
    worst_estimate = std::max(worst_estimate, std::abs(zd + 2.0 - *estimate_filter));
    worst_truth = std::max(worst_truth, std::abs(zd + 2.0 - *truth_filter));
  }
  std::printf(
      "on the estimate, t = 15-40 s: altitude error (truth) mean %+.4f m, RMS %.4f m, max |e| "
      "%.4f m over %d states; z_d + 2 vs the filter over nav_state's z + altitude: max %.2e m "
      "(%d states from 20 s, %d without a valid altitude), vs the same over the true seabed: "
      "max %.4f m\n",
      hold.mean(), hold.rms(), hold.max_abs, hold.n, worst_estimate, compared, invalid,
      worst_truth);
  EXPECT_GT(compared, 3900);
  EXPECT_LT(worst_estimate, 1e-6);
  EXPECT_GT(worst_truth, 0.01);
  EXPECT_LT(hold.max_abs, 0.15);
}

// Proves a hull driven into the seabed by its own thrusters stays on it: the controller holds
// z = 14 m where the seabed under the start is at 12 m, so it pushes down with all it has; the
// contact holds the hull's bottom at the seabed (within the spring's compression), never below
// it by 5 mm, and the record says ON BOTTOM (the dashboard's line: tests/monitor).
TEST(SeabedTest, DrivenIntoTheSeabedItStaysOnIt) {
  const std::string dir = fresh_dir("seabed_landing");
  run_sim(kLanding, "105", dir, 20.0);
  const CsvTable contact = CsvTable::read(dir + "/csv/seabed_contact.csv");
  ASSERT_GT(contact.rows(), 3900u);
  double deepest = 0.0, force = 0.0, penetration = 0.0;
  int on_bottom = 0;
  for (std::size_t i = 0; i < contact.rows(); ++i) {
    deepest = std::max(deepest, -contact.number(i, "lowest_clearance"));
    if (contact.number(i, "sim_time") < 10.0) continue;
    on_bottom += contact.number(i, "on_bottom") != 0.0;
    force = contact.number(i, "normal_force");
    penetration = contact.number(i, "max_penetration");
  }
  std::printf(
      "landing: on bottom in %d of the states after 10 s; normal force %.1f N, "
      "penetration %.3g m at the end; deepest a hull point went %.3g m\n",
      on_bottom, force, penetration, deepest);
  EXPECT_EQ(on_bottom, 2000);
  EXPECT_GT(force, 50.0);  // the thrusters' push, not only the 1 N of net weight
  EXPECT_LT(deepest, 0.005);
}

}  // namespace
}  // namespace rovsim::testing
