// Tests of navigation/navigator.h: answers that do not depend on when the samples arrive, the
// lockstep readiness rule, and the start from the first running state.
#include "navigation/navigator.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr double kStateHz = 200.0;  // the paper's state rate

// A vehicle in a steady turn at 10 m depth and more: u = 0.5 m/s, r = 0.05 rad/s, w = 0.1 m/s
// (below the DVL's min_depth, above its max altitude: bottom-locked throughout).
TrueState truth_at(int k) {
  TrueState s;
  s.t = k / kStateHz;
  const double psi = 0.05 * s.t;
  s.eta << 10.0 * std::sin(psi), 10.0 * (1.0 - std::cos(psi)), 10.0 + 0.1 * s.t, 0.0, 0.0,
      std::remainder(psi, 2.0 * M_PI);
  s.nu << 0.5, 0.0, 0.1, 0.0, 0.0, 0.05;
  return s;
}

NavigatorConfig test_config() {
  NavigatorConfig c;
  c.filter = NavigationConfig::matched_to(c.sensors);
  return c;
}

template <typename M>
void feed(Navigator& n, const std::vector<M>& samples) {
  for (const M& m : samples) n.add(m);
}

// Proves the lockstep rule makes the estimate independent of arrival: navigator A gets each
// state's samples at once, navigator B gets them in bursts every 37 states (and answers each
// state only when complete, as rov_navigator does); every answer of both is bit-identical.
TEST(NavigatorTest, AnswersDoNotDependOnWhenSamplesArrive) {
  const NavigatorConfig config = test_config();
  SensorSampler sampler(config.sensors);
  Navigator a(config);
  Navigator b(config);
  struct Waiting {
    double t;
    SensorCounts expected;
  };
  std::vector<Waiting> b_waiting;
  SensorOutputs burst;
  std::vector<NavState> a_answers, b_answers;
  SensorOutputs out;
  for (int k = 0; k < 2000; ++k) {
    const TrueState truth = truth_at(k);
    sampler.step(truth, out);
    const SensorCounts ea = a.on_state(truth.t, true, truth.eta, truth.nu);
    const SensorCounts eb = b.on_state(truth.t, true, truth.eta, truth.nu);
    EXPECT_EQ(ea, eb);
    feed(a, out.dvl), feed(a, out.depth), feed(a, out.ahrs), feed(a, out.usbl);
    ASSERT_TRUE(a.complete(ea));
    a_answers.push_back(a.answer(truth.t, ea));
    burst.dvl.insert(burst.dvl.end(), out.dvl.begin(), out.dvl.end());
    burst.depth.insert(burst.depth.end(), out.depth.begin(), out.depth.end());
    burst.ahrs.insert(burst.ahrs.end(), out.ahrs.begin(), out.ahrs.end());
    burst.usbl.insert(burst.usbl.end(), out.usbl.begin(), out.usbl.end());
    b_waiting.push_back({truth.t, eb});
    if (k % 37 == 36 || k == 1999) {
      feed(b, burst.dvl), feed(b, burst.depth), feed(b, burst.ahrs), feed(b, burst.usbl);
      burst = SensorOutputs{};
    }
    while (!b_waiting.empty() && b.complete(b_waiting.front().expected)) {
      b_answers.push_back(b.answer(b_waiting.front().t, b_waiting.front().expected));
      b_waiting.erase(b_waiting.begin());
    }
  }
  ASSERT_EQ(a_answers.size(), b_answers.size());
  for (std::size_t i = 0; i < a_answers.size(); ++i) {
    ASSERT_EQ(a_answers[i].eta, b_answers[i].eta) << "answer " << i;
    ASSERT_EQ(a_answers[i].covariance, b_answers[i].covariance) << "answer " << i;
  }
}

// Proves a state is not complete until every sample the timeline has out by its time arrived:
// at t = 5 ms the AHRS sample measured at t = 0 (latency 5 ms) is due.
TEST(NavigatorTest, StateWaitsForTheSamplesPublishedByItsTime) {
  const NavigatorConfig config = test_config();
  SensorSampler sampler(config.sensors);
  Navigator n(config);
  SensorOutputs out;
  sampler.step(truth_at(0), out);
  EXPECT_TRUE(n.complete(n.on_state(0.0, true, truth_at(0).eta, truth_at(0).nu)));
  sampler.step(truth_at(1), out);
  const SensorCounts expected = n.on_state(truth_at(1).t, true, truth_at(1).eta, truth_at(1).nu);
  EXPECT_EQ(expected[static_cast<int>(SensorId::kAhrs)], 1u);
  EXPECT_FALSE(n.complete(expected));
  feed(n, out.ahrs);
  EXPECT_TRUE(n.complete(expected));
}

// Proves the start: before the first running state the answer is the true state given
// (not initialised); at the first running state the filter starts from a guess 7 m, 1 m and
// 90° off the truth with σ saying so (10 m, 2 m, 180°), not from the truth; the first samples
// decide: the heading is within 3° once the first AHRS sample is in (5 ms later; σ 1°), the
// depth within 0.1 m after the first depth sample (20 ms; σ 1.5 cm); x, y within 1 m after the
// first USBL fix (measured at the start, fused 1 s later; σ ≈ 0.1 m at 10 m); every error is
// inside 3σ from then on, and after 10 s the position error is below 0.5 m and the heading
// error below 2°.
TEST(NavigatorTest, StartsFromItsFirstMeasurementsAndConverges) {
  constexpr double kSigmaBound = 3.0;
  NavigatorConfig config = test_config();
  config.initial_guess_position_m = Vector3d(5.0, -5.0, 9.0);
  config.initial_guess_euler_rad = Vector3d(0.0, 0.0, M_PI / 2.0);
  SensorSampler sampler(config.sensors);
  Navigator n(config);
  const TrueState t0 = truth_at(0);
  n.on_state(0.0, false, t0.eta, t0.nu);
  const NavState held = n.answer(0.0, n.received());
  EXPECT_FALSE(n.initialized());
  EXPECT_EQ(held.eta, t0.eta);
  SensorOutputs out;
  NavState last;
  TrueState truth;
  for (int k = 1; k <= 2000; ++k) {
    truth = truth_at(k);
    sampler.step(truth, out);
    const SensorCounts e = n.on_state(truth.t, true, truth.eta, truth.nu);
    feed(n, out.dvl), feed(n, out.depth), feed(n, out.ahrs), feed(n, out.usbl);
    last = n.answer(truth.t, e);
    Vector6d error = last.eta - truth.eta;
    for (int i = 3; i < 6; ++i) error[i] = std::remainder(error[i], 2.0 * M_PI);
    if (k == 1) {  // the guess, as uncertain as configured
      EXPECT_NEAR(error[0], 5.0, 0.1);
      EXPECT_NEAR(std::sqrt(last.covariance(0, 0)), 10.0, 0.1);
      EXPECT_NEAR(std::sqrt(last.covariance(5, 5)), M_PI, 0.01);
    }
    if (k == 3) {
      EXPECT_LT(std::abs(error[5]), 3.0 * M_PI / 180.0) << "t = " << truth.t;
    }
    if (k == 6) {
      EXPECT_LT(std::abs(error[2]), 0.1) << "t = " << truth.t;
    }
    if (truth.t >= 1.2) {
      if (truth.t < 1.21) {
        EXPECT_LT(error.head<2>().norm(), 1.0) << "t = " << truth.t;
      }
      for (int i = 0; i < 6; ++i) {
        EXPECT_LT(std::abs(error[i]), kSigmaBound * std::sqrt(last.covariance(i, i)))
            << "t = " << truth.t << " component " << i;
      }
    }
  }
  EXPECT_TRUE(n.initialized());
  EXPECT_LT((last.eta.head<3>() - truth.eta.head<3>()).norm(), 0.5);
  EXPECT_LT(std::abs(std::remainder(last.eta[5] - truth.eta[5], 2.0 * M_PI)), 2.0 * M_PI / 180.0);
}

// Proves config/paper-sensed/navigator.yaml is read whole: the vehicle model of the plant's
// vehicle file (the paper's 2500 kg, eight ideal thrusters), the start from the measurements
// with heading σ 180°, the current's walk; and a bad prediction or start is refused naming the
// file, the key and the value.
TEST(NavigatorTest, ReadsTheShippedFileAndRefusesBadChoices) {
  const std::string dir = std::string(ROVSIM_SOURCE_DIR) + "/config/paper-sensed";
  const ConfigNode root = ConfigNode::load_file(dir + "/navigator.yaml");
  const NavigatorConfig c = NavigatorConfig::from_config(root);
  EXPECT_TRUE(c.filter.use_vehicle_model);
  EXPECT_EQ(c.filter.vehicle.mass, 2500.0);
  EXPECT_EQ(c.configuration.cols(), 8);
  EXPECT_FALSE(c.start_from_truth);
  EXPECT_NEAR(c.initial_attitude_sigma_rad[2], M_PI, 1e-12);
  EXPECT_EQ(c.filter.current_walk, 0.1);
  const auto message = [&](const std::string& yaml) {
    try {
      NavigatorConfig::from_config(
          ConfigNode::from_string("sensors_file: " + dir + "/sensors.yaml\n" + yaml, "n.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("prediction: kalman").find("n.yaml: key 'prediction'"), std::string::npos);
  EXPECT_NE(message("start: somewhere").find("'start'"), std::string::npos);
  EXPECT_NE(message("vehicle_file: v.yaml").find("'vehicle_file'"), std::string::npos);
  EXPECT_NE(message("process_noise: {current_m_s_per_sqrt_s: -1}").find("current_m_s_per_sqrt_s"),
            std::string::npos);
  EXPECT_EQ(c.altitude_source, NavigatorConfig::AltitudeSource::kDvl);  // the default
  EXPECT_NE(message("altitude_source: sonar").find("'altitude_source'"), std::string::npos);
  // paper-sensed has no altimeter: the navigator cannot take its altitude from one.
  EXPECT_NE(message("altitude_source: altimeter").find("altimeter.enabled"), std::string::npos);
  const std::string survey = std::string(ROVSIM_SOURCE_DIR) + "/config/bluerov2-survey";
  const NavigatorConfig a = NavigatorConfig::from_config(ConfigNode::from_string(
      "sensors_file: " + survey + "/sensors.yaml\naltitude_source: altimeter\n", "n.yaml"));
  EXPECT_EQ(a.altitude_source, NavigatorConfig::AltitudeSource::kAltimeter);
}

// The altimeter's range made vertical: the nearest echo of its 30° cone is straight below while
// the tilt is within 15°, and on the cone's edge beyond; the closed form, and the sensor model
// itself over a flat seabed 6 m below, rolled and pitched: beyond 15° exact (an edge ray lies
// in the plane of the tilt), within it as close as the model's nine rays come to the vertical
// (its nearest ray at most 7.5° from it).
TEST(NavigatorTest, AltimeterRangeBecomesAltitudeByTheAttitude) {
  const double width = 30.0 * M_PI / 180.0;
  EXPECT_DOUBLE_EQ(altimeter_altitude(5.0, 0.0, 0.0, width), 5.0);
  EXPECT_DOUBLE_EQ(altimeter_altitude(5.0, 10.0 * M_PI / 180.0, 0.0, width), 5.0);
  EXPECT_NEAR(altimeter_altitude(5.0, 25.0 * M_PI / 180.0, 0.0, width),
              5.0 * std::cos(10.0 * M_PI / 180.0), 1e-12);
  AltimeterConfig config;
  config.enabled = true;
  config.sigma_fraction = 0.0;
  AltimeterModel model(config, 1);
  const Seabed seabed = Seabed::flat(26.0);
  const double deg = M_PI / 180.0;
  const Vector3d attitudes[] = {{0.0, 0.0, 0.3},         {12.0 * deg, 0.0, 0.0},
                                {0.0, -14.0 * deg, 1.0}, {25.0 * deg, 0.0, 0.0},
                                {0.0, 35.0 * deg, 2.0},  {-30.0 * deg, 0.0, -1.0}};
  for (const Vector3d& euler : attitudes) {
    TrueState truth;
    truth.eta << 1.0, 2.0, 20.0, euler;
    const AltimeterMeasurement m = model.sample(truth, seabed);
    ASSERT_TRUE(m.valid);
    const double altitude = altimeter_altitude(m.true_range_m, euler[0], euler[1], width);
    const double tilt = std::max(std::abs(euler[0]), std::abs(euler[1]));
    if (tilt > 15.0 * deg) {
      EXPECT_NEAR(altitude, 6.0, 1e-9) << "roll " << euler[0] / deg << ", pitch " << euler[1] / deg
                                       << ": range " << m.true_range_m;
    } else {
      EXPECT_GE(altitude, 6.0 - 1e-9);
      EXPECT_LE(altitude, 6.0 / std::cos(7.5 * deg)) << "tilt " << tilt / deg;
    }
  }
}

// altitude_source: altimeter: nav_state's altitude is the altimeter's (the DVL's is not taken
// even when it is there), and a lockstep answer waits for the altimeter's samples, counted as
// rov_sensors publishes them; with the DVL (the default) the altimeter is neither waited for nor
// taken.
TEST(NavigatorTest, AltitudeFromTheAltimeter) {
  NavigatorConfig config = test_config();
  config.sensors.seabed = Seabed::flat(30.0);
  config.sensors.altimeter.enabled = true;
  NavigatorConfig with_dvl = config;
  config.altitude_source = NavigatorConfig::AltitudeSource::kAltimeter;
  SensorSampler sampler(config.sensors);
  Navigator n(config);
  Navigator d(with_dvl);
  SensorOutputs out;
  std::uint64_t altimeter_out = 0;
  int answered_with_altitude = 0;
  double worst = 0.0;
  int differ = 0;  // answers whose altitude is not the DVL navigator's
  for (int k = 0; k < 2000; ++k) {
    const TrueState truth = truth_at(k);
    sampler.step(truth, out);
    altimeter_out += out.altimeter.size();
    const SensorCounts e = n.on_state(truth.t, true, truth.eta, truth.nu);
    const SensorCounts ed = d.on_state(truth.t, true, truth.eta, truth.nu);
    ASSERT_EQ(e[kAltimeterCount], altimeter_out) << "t = " << truth.t;  // as rov_sensors
    EXPECT_EQ(ed[kAltimeterCount], 0u);
    for (Navigator* x : {&n, &d}) {
      feed(*x, out.dvl), feed(*x, out.depth), feed(*x, out.ahrs), feed(*x, out.usbl);
    }
    if (!out.altimeter.empty()) {
      EXPECT_FALSE(n.complete(e)) << "t = " << truth.t;
    }
    feed(n, out.altimeter);
    feed(d, out.altimeter);
    ASSERT_TRUE(n.complete(e));
    ASSERT_TRUE(d.complete(ed));
    n.answer(truth.t, e);
    d.answer(truth.t, ed);
    const double true_altitude = 30.0 - truth.eta[2];
    const std::optional<double> a = n.altitude(truth.t);
    if (altimeter_out == 0) {
      EXPECT_FALSE(a.has_value()) << "t = " << truth.t;
    }
    if (a) {
      ++answered_with_altitude;
      worst = std::max(worst, std::abs(*a - true_altitude));
      const std::optional<double> from_dvl = d.altitude(truth.t);
      if (from_dvl && *from_dvl != *a) ++differ;
    }
  }
  EXPECT_GT(altimeter_out, 90u);  // 10 Hz for 10 s
  EXPECT_GT(answered_with_altitude, 1900);
  // σ 0.5 % of ~19 m is 0.1 m: within 4σ.
  EXPECT_LT(worst, 0.4);
  std::printf("altitude from the altimeter: %d answers, worst error %.3f m\n",
              answered_with_altitude, worst);
  // The DVL's navigator has the DVL's altitude (its beams'), not the altimeter's.
  EXPECT_GT(differ, 1500);
}

}  // namespace
}  // namespace rovsim
