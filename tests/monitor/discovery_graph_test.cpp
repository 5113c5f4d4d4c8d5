#include "monitor/discovery_graph.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

const std::string kPlant = "01.0f.aa.00.00.00.00.00.01.00.00.00";
const std::string kController = "01.0f.bb.00.00.00.00.00.01.00.00.00";
const std::string kStranger = "01.10.cc.00.00.00.00.00.01.00.00.00";

DiscoveryGraph loop_graph() {
  DiscoveryGraph g;
  g.participant_seen(kPlant, {"rov_plant", "eProsima Fast DDS"});
  g.participant_seen(kController, {"rov_controller", "eProsima Fast DDS"});
  g.endpoint_seen(kPlant + "|w1", {kPlant, "rovsim/state", "rovsim::msg::VehicleState", true});
  g.endpoint_seen(kController + "|r1",
                  {kController, "rovsim/state", "rovsim::msg::VehicleState", false});
  g.endpoint_seen(kController + "|w1",
                  {kController, "rovsim/wrench_cmd", "rovsim::msg::WrenchCommand", true});
  return g;
}

// Each topic lists the participants that publish and subscribe it, by name, sorted by topic.
TEST(DiscoveryGraphTest, TopicsWithTheirPublishersAndSubscribers) {
  DiscoveryGraph g = loop_graph();
  // A reader whose participant is not known (yet) is shown by its GUID prefix.
  g.endpoint_seen(kStranger + "|r1", {kStranger, "other/thing", "pkg::Thing", false});
  const std::vector<TopicUse> topics = g.topics();
  ASSERT_EQ(topics.size(), 3u);
  EXPECT_EQ(topics[0].topic, "other/thing");
  EXPECT_EQ(topics[0].subscribers, std::vector<std::string>{kStranger});
  EXPECT_EQ(topics[1].topic, "rovsim/state");
  EXPECT_EQ(topics[1].type, "rovsim::msg::VehicleState");
  EXPECT_EQ(topics[1].publishers, std::vector<std::string>{"rov_plant"});
  EXPECT_EQ(topics[1].subscribers, std::vector<std::string>{"rov_controller"});
  EXPECT_EQ(topics[2].topic, "rovsim/wrench_cmd");
  EXPECT_TRUE(topics[2].subscribers.empty());
}

// One name used with two types is two entries, so a type mismatch is visible.
TEST(DiscoveryGraphTest, SameNameTwoTypesAreListedApart) {
  DiscoveryGraph g = loop_graph();
  g.endpoint_seen(kStranger + "|r1", {kStranger, "rovsim/state", "other::State", false});
  const std::vector<TopicUse> topics = g.topics();
  ASSERT_EQ(topics.size(), 3u);
  EXPECT_EQ(topics[0].type, "other::State");
  EXPECT_EQ(topics[1].type, "rovsim::msg::VehicleState");
}

// A lost participant takes its endpoints with it; a lost endpoint goes alone.
TEST(DiscoveryGraphTest, LostParticipantsAndEndpointsAreForgotten) {
  DiscoveryGraph g = loop_graph();
  g.endpoint_lost(kController + "|w1");
  EXPECT_EQ(g.topics().size(), 1u);
  g.participant_lost(kPlant);
  EXPECT_EQ(g.participants().size(), 1u);
  ASSERT_EQ(g.topics().size(), 1u);
  EXPECT_TRUE(g.topics()[0].publishers.empty());
}

// The listing: participants with prefix, name and vendor; topics with type and both sides.
TEST(DiscoveryGraphTest, RenderedListing) {
  DiscoveryGraph g;
  g.participant_seen(kPlant, {"rov_plant", "eProsima Fast DDS"});
  g.participant_seen(kStranger, {"", "Eclipse Cyclone DDS"});
  g.endpoint_seen(kPlant + "|w1", {kPlant, "rovsim/state", "rovsim::msg::VehicleState", true});
  EXPECT_EQ(render_discovery(g),
            "participants (2):\n"
            "  " +
                kPlant +
                "  rov_plant  [eProsima Fast DDS]\n"
                "  " +
                kStranger +
                "  (no name)  [Eclipse Cyclone DDS]\n"
                "topics (1):\n"
                "  rovsim/state  (rovsim::msg::VehicleState)\n"
                "    publishers:  rov_plant\n"
                "    subscribers: -\n");
}

// Vendor ids of the RTPS vendor list, and a readable fallback for the others.
TEST(DiscoveryGraphTest, VendorNames) {
  EXPECT_EQ(dds_vendor_name(0x01, 0x0f), "eProsima Fast DDS");
  EXPECT_EQ(dds_vendor_name(0x01, 0x10), "Eclipse Cyclone DDS");
  EXPECT_EQ(dds_vendor_name(0x02, 0x05), "vendor 02.05");
}

}  // namespace
}  // namespace rovsim
