#include "foxglove/ws_protocol.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "foxglove/client_session.h"

namespace rovsim::foxglove {
namespace {

using nlohmann::json;

// serverInfo carries capabilities as an array, and advertise every field a client reads,
// schemaEncoding among them (without it a cdr channel is read as ROS 2 .msg).
TEST(WsProtocolTest, ServerInfoAndAdvertiseCarryWhatClientsRead) {
  const json info = json::parse(server_info_json("rov_foxglove", {"clientPublish"}, {"json"}, "7"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["capabilities"], json::array({"clientPublish"}));
  EXPECT_EQ(info["supportedEncodings"], json::array({"json"}));
  const json ad = json::parse(advertise_json(
      {{3, "rovsim/state", "cdr", "rovsim::msg::VehicleState", "module rovsim {};", "omgidl"}}));
  EXPECT_EQ(ad["op"], "advertise");
  ASSERT_EQ(ad["channels"].size(), 1u);
  const json& c = ad["channels"][0];
  EXPECT_EQ(c["id"], 3);
  EXPECT_EQ(c["topic"], "rovsim/state");
  EXPECT_EQ(c["encoding"], "cdr");
  EXPECT_EQ(c["schemaName"], "rovsim::msg::VehicleState");
  EXPECT_EQ(c["schema"], "module rovsim {};");
  EXPECT_EQ(c["schemaEncoding"], "omgidl");
}

// The data frame is 0x01 | u32 subscription id | u64 log time | payload, little-endian.
TEST(WsProtocolTest, MessageDataFrameLayout) {
  const std::uint8_t payload[] = {0x00, 0x01, 0x00, 0x00, 0xAB};
  std::string frame;
  message_data_frame(0x01020304u, 0x1122334455667788ull, payload, sizeof payload, frame);
  ASSERT_EQ(frame.size(), kMessageDataHeaderBytes + sizeof payload);
  const std::string expected_header("\x01\x04\x03\x02\x01\x88\x77\x66\x55\x44\x33\x22\x11", 13);
  EXPECT_EQ(frame.substr(0, 13), expected_header);
  EXPECT_EQ(static_cast<std::uint8_t>(frame.back()), 0xAB);
}

// Subscribe, unsubscribe and clientPublish's advertise are parsed; malformed text is refused
// with a reason, never thrown.
TEST(WsProtocolTest, ParsesClientMessages) {
  const ClientMessage sub = parse_client_message(
      R"({"op":"subscribe","subscriptions":[{"id":5,"channelId":2},{"id":6,"channelId":9}]})");
  ASSERT_EQ(sub.op, ClientMessage::Op::kSubscribe);
  ASSERT_EQ(sub.subscriptions.size(), 2u);
  EXPECT_EQ(sub.subscriptions[1], std::make_pair(6u, 9u));
  const ClientMessage unsub = parse_client_message(R"({"op":"unsubscribe","subscriptionIds":[5]})");
  ASSERT_EQ(unsub.op, ClientMessage::Op::kUnsubscribe);
  EXPECT_EQ(unsub.ids, std::vector<std::uint32_t>{5});
  const ClientMessage ad = parse_client_message(
      R"({"op":"advertise","channels":[{"id":1,"topic":"rovsim/disturbance_cmd","encoding":"json","schemaName":"rovsim.InjectCommand"}]})");
  ASSERT_EQ(ad.op, ClientMessage::Op::kAdvertise);
  EXPECT_EQ(ad.channels.at(0).topic, "rovsim/disturbance_cmd");
  for (const char* bad : {"not json", R"({"op":"subscribe"})", R"({"op":"fly"})",
                          R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":2}]})"}) {
    const ClientMessage m = parse_client_message(bad);
    EXPECT_EQ(m.op, ClientMessage::Op::kInvalid) << bad;
    EXPECT_FALSE(m.error.empty()) << bad;
  }
}

// A client's binary message is 0x01 | u32 channel | payload; shorter or other opcodes refused.
TEST(WsProtocolTest, ParsesClientData) {
  const std::uint8_t data[] = {0x01, 0x07, 0x00, 0x00, 0x00, '{', '}'};
  const ClientData d = parse_client_data(data, sizeof data);
  ASSERT_TRUE(d.valid);
  EXPECT_EQ(d.channel_id, 7u);
  EXPECT_EQ(d.size, 2u);
  EXPECT_FALSE(parse_client_data(data, 4).valid);
  const std::uint8_t other[] = {0x02, 0, 0, 0, 0};
  EXPECT_FALSE(parse_client_data(other, sizeof other).valid);
}

// Subscriptions map a client's ids to channels; an unknown channel, a reused id and an
// unknown unsubscribe are reported and change nothing.
TEST(ClientSessionTest, SubscribeAndUnsubscribe) {
  ClientSession s;
  const auto exists = [](std::uint32_t id) { return id >= 1 && id <= 3; };
  auto problems = s.apply(
      parse_client_message(
          R"({"op":"subscribe","subscriptions":[{"id":10,"channelId":1},{"id":11,"channelId":1},{"id":12,"channelId":4}]})"),
      exists);
  EXPECT_EQ(problems.size(), 1u);  // channel 4
  EXPECT_EQ(s.subscriptions_of(1), (std::vector<std::uint32_t>{10, 11}));
  problems = s.apply(
      parse_client_message(R"({"op":"subscribe","subscriptions":[{"id":10,"channelId":2}]})"),
      exists);
  EXPECT_EQ(problems.size(), 1u);  // id 10 in use
  EXPECT_TRUE(s.subscriptions_of(2).empty());
  problems =
      s.apply(parse_client_message(R"({"op":"unsubscribe","subscriptionIds":[10,99]})"), exists);
  EXPECT_EQ(problems.size(), 1u);  // 99
  EXPECT_EQ(s.subscriptions_of(1), (std::vector<std::uint32_t>{11}));
  EXPECT_EQ(s.subscription_count(), 1u);
}

// A client channel is known from its advertise until its unadvertise.
TEST(ClientSessionTest, ClientChannels) {
  ClientSession s;
  const auto none = [](std::uint32_t) { return false; };
  s.apply(
      parse_client_message(
          R"({"op":"advertise","channels":[{"id":4,"topic":"rovsim/controller_cmd","encoding":"json"}]})"),
      none);
  ASSERT_TRUE(s.client_channel(4).has_value());
  EXPECT_EQ(s.client_channel(4)->topic, "rovsim/controller_cmd");
  s.apply(parse_client_message(R"({"op":"unadvertise","channelIds":[4]})"), none);
  EXPECT_FALSE(s.client_channel(4).has_value());
}

}  // namespace
}  // namespace rovsim::foxglove
