// Tests of sensors/sensor_sampler.h: when each sensor measures and publishes on the plant's
// states, and that the samples carry the time they measured.
#include "sensors/sensor_sampler.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr double kStateHz = 200.0;  // the paper's state rate (config/paper/plant.yaml)
constexpr double kTimeTolerance = 1e-9;

// The true state of a vehicle diving at 0.25 m/s from 5 m, its sim time t = k / 200 Hz.
TrueState truth_at(int k) {
  TrueState s;
  s.t = k / kStateHz;
  s.eta << 1.0, 2.0, 5.0 + 0.25 * s.t, 0.0, 0.0, 0.3;
  s.nu << 0.5, 0.0, 0.25, 0.0, 0.0, 0.0;
  return s;
}

// Proves the timeline's counts over 2 s of 200 Hz states (t = 0 … 1.995 s): the AHRS (50 Hz,
// latency 5 ms) measures at 0, 0.02, …, 1.98 s (100 samples), all published by 1.985 s; the
// USBL (1 Hz, latency 1 s) measures at 0 and 1 s, and only the first (out at 1.0 s) is
// published by 1.995 s; the DVL (8 Hz) measures at the first state at or after each k/8 s.
TEST(SensorTimelineTest, PublishesEachSampleAfterItsLatency) {
  const SensorsConfig config;
  SensorTimeline timeline(config);
  int ahrs_measured = 0;
  int usbl_measured = 0;
  int dvl_measured = 0;
  for (int k = 0; k < 400; ++k) {
    const SensorTimeline::Tick tick = timeline.advance(k / kStateHz);
    ahrs_measured += tick.measure[static_cast<int>(SensorId::kAhrs)];
    usbl_measured += tick.measure[static_cast<int>(SensorId::kUsbl)];
    dvl_measured += tick.measure[static_cast<int>(SensorId::kDvl)];
    if (k == 199) {
      EXPECT_EQ(timeline.published(SensorId::kUsbl), 0u) << "at 0.995 s";
    }
    if (k == 200) {
      EXPECT_EQ(timeline.published(SensorId::kUsbl), 1u) << "at 1.0 s";
    }
  }
  EXPECT_EQ(ahrs_measured, 100);
  EXPECT_EQ(timeline.published(SensorId::kAhrs), 100u);
  EXPECT_EQ(usbl_measured, 2);
  EXPECT_EQ(timeline.published(SensorId::kUsbl), 1u);
  EXPECT_EQ(dvl_measured, 16);  // 0, 0.125, …, 1.875 s
}

// Proves a repeated state (a lockstep resend, same sim time) measures and publishes nothing.
TEST(SensorTimelineTest, RepeatedStateMeasuresNothing) {
  SensorTimeline timeline{SensorsConfig{}};
  const SensorTimeline::Tick first = timeline.advance(0.0);
  EXPECT_TRUE(first.measure[static_cast<int>(SensorId::kAhrs)]);
  const SensorTimeline::Tick again = timeline.advance(0.0);
  for (int s = 0; s < kSensorCount; ++s) {
    EXPECT_FALSE(again.measure[s]);
    EXPECT_EQ(again.publish[s], 0);
  }
}

// Proves every sample comes out stamped with the time it measured, latency_s before the state
// that publishes it (within one state period, 5 ms), in the timeline's numbers, and that the
// measured values are the truth plus noise of the YAML's size (depth: |error| < 6 σ + q).
TEST(SensorSamplerTest, SamplesCarryTheirMeasurementTime) {
  const SensorsConfig config;
  SensorSampler sampler(config);
  SensorOutputs out;
  std::uint64_t depth_out = 0;
  std::uint64_t usbl_out = 0;
  for (int k = 0; k < 1000; ++k) {
    const TrueState truth = truth_at(k);
    sampler.step(truth, out);
    for (const DepthMeasurement& m : out.depth) {
      const double lag = truth.t - m.measurement_time;
      EXPECT_GE(lag + kTimeTolerance, config.depth.latency_s);
      EXPECT_LT(lag, config.depth.latency_s + 1.0 / kStateHz);
      const double true_depth = 5.0 + 0.25 * m.measurement_time;
      EXPECT_LT(std::abs(m.depth_m - true_depth),
                6.0 * config.depth.depth.sigma + config.depth.depth.quantization);
      ++depth_out;
    }
    for (const UsblMeasurement& m : out.usbl) {
      EXPECT_NEAR(truth.t - m.measurement_time, config.usbl.latency_s, 1.0 / kStateHz);
      ++usbl_out;
    }
  }
  EXPECT_EQ(depth_out, sampler.timeline().published(SensorId::kDepth));
  EXPECT_EQ(usbl_out, sampler.timeline().published(SensorId::kUsbl));
  EXPECT_EQ(depth_out, 50u);  // 10 Hz over 5 s, each out 20 ms later: 0 … 4.9 s
}

// Proves the samples depend on the seed only: two samplers of one seed give bit-identical
// samples, another seed different ones.
TEST(SensorSamplerTest, SameSeedSameSamples) {
  SensorsConfig config;
  SensorSampler a(config);
  SensorSampler b(config);
  config.seed = 2;
  SensorSampler c(config);
  SensorOutputs oa, ob, oc;
  bool differs = false;
  for (int k = 0; k < 400; ++k) {
    a.step(truth_at(k), oa);
    b.step(truth_at(k), ob);
    c.step(truth_at(k), oc);
    ASSERT_EQ(oa.ahrs.size(), ob.ahrs.size());
    for (std::size_t i = 0; i < oa.ahrs.size(); ++i) {
      EXPECT_EQ(oa.ahrs[i].euler, ob.ahrs[i].euler);
      differs = differs || oa.ahrs[i].euler != oc.ahrs[i].euler;
    }
  }
  EXPECT_TRUE(differs);
}

// Proves the faults, applied at the state of t = 1 s as rov_sensors applies a command: a DVL
// dropout loses every DVL sample measured in its window [1, 3) s, a depth bias
// step of 0.5 m shifts every later depth by 0.5 m (beyond 6 σ), a heading jump of 10° the
// heading by 10°.
TEST(SensorSamplerTest, FaultsShowInTheSamples) {
  SensorsConfig config;
  config.dvl.dropout.probability = 0.0;
  config.dvl.bottom_lock.enabled = false;
  SensorSampler sampler(config);
  SensorOutputs out;
  for (int k = 0; k < 1000; ++k) {
    const TrueState truth = truth_at(k);
    if (k == 200) {  // t = 1 s
      sampler.dvl_dropout(truth.t, 2.0);
      sampler.depth_bias_step(0.5);
      sampler.heading_jump(10.0 * M_PI / 180.0);
    }
    sampler.step(truth, out);
    for (const DvlMeasurement& m : out.dvl) {
      const bool in_window = m.measurement_time >= 1.0 && m.measurement_time < 3.0;
      EXPECT_EQ(m.valid, !in_window) << "t = " << m.measurement_time;
    }
    // Samples measured from t = 1 s on carry the offsets (those still queued for their
    // latency were measured before).
    for (const DepthMeasurement& m : out.depth) {
      const double offset = m.measurement_time >= 1.0 ? 0.5 : 0.0;
      EXPECT_NEAR(m.depth_m - (5.0 + 0.25 * m.measurement_time), offset, 0.1);
    }
    for (const AhrsMeasurement& m : out.ahrs) {
      const double jump = m.measurement_time >= 1.0 ? 10.0 * M_PI / 180.0 : 0.0;
      EXPECT_NEAR(m.euler[2] - 0.3, jump, 5.0 * config.ahrs.heading.sigma);
    }
  }
}

}  // namespace
}  // namespace rovsim
