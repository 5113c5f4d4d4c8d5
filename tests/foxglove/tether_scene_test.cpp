#include "foxglove/tether_scene.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace rovsim::foxglove {
namespace {

using nlohmann::json;

std::vector<double> cable(int nodes) {
  std::vector<double> out;
  for (int i = 0; i < nodes; ++i) {
    out.push_back(-20.0 + i);  // north
    out.push_back(0.5 * i);    // east
    out.push_back(0.25 * i);   // down
  }
  return out;
}

// Proves the cable is one LINE_STRIP in the world frame through every node, NED turned to the
// viewer's z-up world (east → −y, depth → −z), node 0 first; the label at the vehicle's end
// gives the tension there and at the top; the entity is <prefix>/tether at the sample's time.
TEST(TetherSceneTest, LineThroughEveryNodeInWorld) {
  TetherScene scene("rov1/tether");
  ASSERT_TRUE(scene.on_tether(12.5, cable(51), 2.34, 3.5, 3.5, 1557.0, false));
  double t = 0.0;
  const json update = json::parse(scene.take_update(t));
  EXPECT_EQ(t, 12.5);
  ASSERT_EQ(update["entities"].size(), 1u);
  const json& entity = update["entities"][0];
  EXPECT_EQ(entity["id"], "rov1/tether");
  EXPECT_EQ(entity["frame_id"], "world");
  EXPECT_EQ(entity["timestamp"]["sec"], 12);
  EXPECT_EQ(entity["timestamp"]["nsec"], 500000000);
  ASSERT_EQ(entity["lines"].size(), 1u);
  const json& line = entity["lines"][0];
  EXPECT_EQ(line["type"], 0);
  ASSERT_EQ(line["points"].size(), 51u);
  EXPECT_EQ(line["points"][0]["x"], -20.0);
  EXPECT_EQ(line["points"][0]["z"], -0.0);
  EXPECT_EQ(line["points"][50]["x"], 30.0);
  EXPECT_EQ(line["points"][50]["y"], -25.0);
  EXPECT_EQ(line["points"][50]["z"], -12.5);
  EXPECT_LT(line["color"]["g"].get<double>(), 1.0);
  EXPECT_GT(line["color"]["g"].get<double>(), 0.3);  // orange, not red
  ASSERT_EQ(entity["texts"].size(), 1u);
  const json& text = entity["texts"][0];
  EXPECT_EQ(text["text"], "tether 2.3 N (top 3.5 N)");
  EXPECT_EQ(text["pose"]["position"]["x"], 30.0);
  EXPECT_EQ(text["pose"]["position"]["z"], -12.5);
  // Nothing new: no second update.
  EXPECT_EQ(scene.take_update(t), "");
}

// Proves a tension past the breaking strength turns the line red and the label into a warning.
TEST(TetherSceneTest, PastBreakingStrengthIsRed) {
  TetherScene scene("rov2/tether");
  ASSERT_TRUE(scene.on_tether(1.0, cable(3), 1600.0, 1700.0, 1700.0, 1557.0, true));
  double t = 0.0;
  const json entity = json::parse(scene.take_update(t))["entities"][0];
  EXPECT_EQ(entity["id"], "rov2/tether");
  EXPECT_EQ(entity["lines"][0]["color"]["r"], 1.0);
  EXPECT_LT(entity["lines"][0]["color"]["g"].get<double>(), 0.2);
  EXPECT_EQ(entity["texts"][0]["text"], "PAST BREAKING STRENGTH 1700 N > 1557 N");
}

// Proves a sample that cannot be drawn (a NaN node, a count that is not 3 per node, one node)
// is ignored: the last good cable stays the one shown.
TEST(TetherSceneTest, UndrawableSampleIsIgnored) {
  TetherScene scene("rov1/tether");
  std::vector<double> nan = cable(5);
  nan[7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(scene.on_tether(1.0, nan, 1.0, 1.0, 1.0, 1557.0, false));
  std::vector<double> ragged = cable(5);
  ragged.pop_back();
  EXPECT_FALSE(scene.on_tether(1.0, ragged, 1.0, 1.0, 1.0, 1557.0, false));
  EXPECT_FALSE(scene.on_tether(1.0, cable(1), 1.0, 1.0, 1.0, 1557.0, false));
  double t = -1.0;
  EXPECT_EQ(scene.take_update(t), "");
  ASSERT_TRUE(scene.on_tether(2.0, cable(5), 1.0, 1.0, 1.0, 1557.0, false));
  EXPECT_FALSE(scene.on_tether(3.0, nan, 1.0, 1.0, 1.0, 1557.0, false));
  const json update = json::parse(scene.take_update(t));
  EXPECT_EQ(t, 2.0);
  EXPECT_EQ(update["entities"][0]["lines"][0]["points"].size(), 5u);
}

}  // namespace
}  // namespace rovsim::foxglove
