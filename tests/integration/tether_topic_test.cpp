// rovsim/tether over the real processes (issue 30, domains 107-108): a rogue writer's NaN node
// is dropped and counted by the reader, never delivered; and a lockstep rov_sim on
// config/bluerov2-tether records the cable in tether.csv, its top at the boat, its last node at
// the vehicle's attachment point (computed here from state.csv and the vehicle file), and a
// tension at both ends.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/config.h"
#include "common/frames.h"
#include "common/topic_endpoints.h"
#include "tests/integration/inject_test_support.h"
#include "tests/integration/process_group.h"
#include "tether/tether_params.h"
#include "vehicle/vehicle_file.h"

namespace rovsim::testing {
namespace {

const std::string kTether = std::string(ROVSIM_SOURCE_DIR) + "/config/bluerov2-tether";

msg::Tether straight_cable(int segments) {
  msg::Tether s;
  s.vehicle_id(1);
  s.sim_time(1.0);
  s.segments(static_cast<std::uint32_t>(segments));
  s.length_m(60.0);
  s.top_tension_n(3.0);
  s.vehicle_tension_n(2.0);
  s.max_tension_n(3.0);
  s.breaking_strength_n(1557.0);
  for (int i = 0; i <= segments; ++i) {
    s.node_position_ned().push_back(-20.0 + 20.0 * i / segments);
    s.node_position_ned().push_back(0.0);
    s.node_position_ned().push_back(5.0 * i / segments);
  }
  return s;
}

bool wait_until(const std::function<bool()>& done, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// Proves a corrupt tether sample from another participant is dropped and counted by a reader
// of rovsim/tether (the monitor's and rov_foxglove's apply the same invalid_reason()): of a good
// sample, one with a NaN node position and one whose node count is not segments + 1, only the
// good one arrives, and the reader counts two rejected.
TEST(TetherTopicTest, NanNodeIsDroppedAndCounted) {
  DdsSettings dds;
  dds.domain_id = 107;
  DdsParticipant writing(dds, "tether_writer");
  DdsParticipant reading(dds, "tether_reader");
  std::atomic<int> delivered{0};
  std::atomic<bool> finite{true};
  TopicReader<msg::TetherPubSubType> reader(reading, topics::kTether, TopicQos::kRecord,
                                            [&](const msg::Tether& s) {
                                              for (double v : s.node_position_ned()) {
                                                if (!std::isfinite(v)) finite = false;
                                              }
                                              ++delivered;
                                            });
  TopicWriter<msg::TetherPubSubType> writer(writing, topics::kTether, TopicQos::kLoop);
  ASSERT_TRUE(wait_until([&] { return writer.matched() > 0; }, 10.0)) << "no match";
  msg::Tether nan = straight_cable(50);
  nan.node_position_ned()[3 * 25 + 2] = std::numeric_limits<double>::quiet_NaN();
  msg::Tether short_list = straight_cable(50);
  short_list.node_position_ned().resize(3 * 50);
  msg::Tether good = straight_cable(50);
  writer.write(nan);
  writer.write(short_list);
  writer.write(good);
  ASSERT_TRUE(wait_until([&] { return delivered.load() >= 1 && reader.rejected() >= 2; }, 10.0))
      << "delivered " << delivered << ", rejected " << reader.rejected();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // nothing more comes
  EXPECT_EQ(delivered.load(), 1);
  EXPECT_EQ(reader.rejected(), 2u);
  EXPECT_TRUE(finite.load());
}

// Proves the tethered scenario's record holds the cable: 3 s of lockstep rov_sim give tether.csv
// one row every 0.1 s of sim time (tether.publish_hz 10), each with segments + 1 = 51 nodes; node
// 0 at plant.yaml's top (the boat's fairlead) and node 50 at p + R(φ, θ, ψ) r_a of the state of
// the same seq (state.csv's pose, the vehicle file's tether_attachment_m); the tension at both
// ends above 0 and below the breaking strength, the largest segment tension at least both.
TEST(TetherTopicTest, LockstepRecordHasTheCable) {
  const std::string out = fresh_dir("tether_topic_run");
  const double duration = 3.0;
  const ExitStatus status = run_lockstep_sim(kTether, 108, out, duration);
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(out + "/rov_sim.log");

  const TetherParams params =
      TetherParams::from_config(ConfigNode::load_file(kTether + "/plant.yaml").section("tether"));
  const Vector3d top = params.top.position(0.0);
  const Vector3d attachment = VehicleDescription::load(kTether + "/vehicle.yaml").tether_attachment;
  ASSERT_GT(attachment.norm(), 0.0) << "the vehicle file names no attachment point";

  const CsvTable state = CsvTable::read(out + "/csv/state.csv");
  std::map<long long, std::size_t> state_row;  // seq → row
  for (std::size_t i = 0; i < state.rows(); ++i) {
    state_row[std::llround(state.number(i, "seq"))] = i;
  }
  const CsvTable tether = CsvTable::read(out + "/csv/tether.csv");
  ASSERT_EQ(tether.rows(), 30u);
  const int nodes = params.segments + 1;
  ASSERT_TRUE(tether.has("z" + std::to_string(nodes - 1)));
  ASSERT_FALSE(tether.has("x" + std::to_string(nodes)));
  double top_error = 0.0, end_error = 0.0, smallest_tension = 1e9;
  for (std::size_t i = 0; i < tether.rows(); ++i) {
    const double t = tether.number(i, "sim_time");
    EXPECT_NEAR(t, 0.1 * static_cast<double>(i + 1), 1e-9);
    EXPECT_EQ(tether.number(i, "segments"), params.segments);
    const auto row = state_row.find(std::llround(tether.number(i, "state_seq")));
    ASSERT_NE(row, state_row.end()) << "no state of the tether's state_seq at t = " << t;
    const std::size_t k = row->second;
    EXPECT_EQ(state.number(k, "sim_time"), t);
    const Vector3d p(state.number(k, "x"), state.number(k, "y"), state.number(k, "z"));
    const Vector3d euler(state.number(k, "phi"), state.number(k, "theta"), state.number(k, "psi"));
    const Vector3d expected_end = p + rotation_from_euler(euler) * attachment;
    const std::string last = std::to_string(nodes - 1);
    const Vector3d node0(tether.number(i, "x0"), tether.number(i, "y0"), tether.number(i, "z0"));
    const Vector3d end(tether.number(i, "x" + last), tether.number(i, "y" + last),
                       tether.number(i, "z" + last));
    top_error = std::max(top_error, (node0 - top).norm());
    end_error = std::max(end_error, (end - expected_end).norm());
    const double vehicle = tether.number(i, "vehicle_tension");
    const double top_tension = tether.number(i, "top_tension");
    smallest_tension = std::min({smallest_tension, vehicle, top_tension});
    EXPECT_GE(tether.number(i, "max_tension"), 0.0) << t;
    EXPECT_LT(tether.number(i, "max_tension"), params.breaking_strength_n) << t;
    EXPECT_EQ(tether.number(i, "over_breaking_strength"), 0.0) << t;
  }
  std::printf(
      "tether.csv: %zu rows of %d nodes; top node off the boat's point by %.3g m, the "
      "vehicle's end off p + R r_a by %.3g m; smallest end tension %.4f N; last: vehicle "
      "%.4f N, top %.4f N\n",
      tether.rows(), nodes, top_error, end_error, smallest_tension,
      tether.number(tether.rows() - 1, "vehicle_tension"),
      tether.number(tether.rows() - 1, "top_tension"));
  EXPECT_LT(top_error, 1e-12);
  EXPECT_LT(end_error, 1e-9);
  EXPECT_GT(smallest_tension, 0.0);
  const nlohmann::json summary = nlohmann::json::parse(read_file(out + "/summary.json"));
  EXPECT_EQ(summary["samples"]["tether"], 30);
}

}  // namespace
}  // namespace rovsim::testing
