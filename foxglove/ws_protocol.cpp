#include "foxglove/ws_protocol.h"

#include <cstring>

#include <nlohmann/json.hpp>

namespace rovsim::foxglove {

using nlohmann::json;

namespace {

void put_le(std::string& out, std::size_t at, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out[at + i] = static_cast<char>((value >> (8 * i)) & 0xff);
}

std::uint32_t get_u32(const json& object, const char* key) {
  const json& value = object.at(key);
  if (!value.is_number_unsigned()) {
    throw std::invalid_argument(std::string("'") + key + "' is not an unsigned integer");
  }
  const std::uint64_t v = value.get<std::uint64_t>();
  if (v > 0xffffffffu) throw std::invalid_argument(std::string("'") + key + "' exceeds 32 bits");
  return static_cast<std::uint32_t>(v);
}

}  // namespace

std::string server_info_json(const std::string& name, const std::vector<std::string>& capabilities,
                             const std::vector<std::string>& supported_encodings,
                             const std::string& session_id) {
  json info = {{"op", "serverInfo"},           {"name", name},
               {"capabilities", capabilities}, {"supportedEncodings", supported_encodings},
               {"metadata", json::object()},   {"sessionId", session_id}};
  return info.dump();
}

std::string advertise_json(const std::vector<Channel>& channels) {
  json list = json::array();
  for (const Channel& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string unadvertise_json(const std::vector<std::uint32_t>& channel_ids) {
  return json{{"op", "unadvertise"}, {"channelIds", channel_ids}}.dump();
}

std::string status_json(StatusLevel level, const std::string& message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

void message_data_frame(std::uint32_t subscription_id, std::uint64_t log_time_ns,
                        const std::uint8_t* payload, std::size_t size, std::string& out) {
  out.resize(kMessageDataHeaderBytes + size);
  out[0] = 0x01;
  put_le(out, 1, subscription_id, 4);
  put_le(out, 5, log_time_ns, 8);
  if (size > 0) std::memcpy(&out[kMessageDataHeaderBytes], payload, size);
}

ClientMessage parse_client_message(const std::string& text) {
  ClientMessage m;
  try {
    const json j = json::parse(text);
    const std::string op = j.at("op").get<std::string>();
    if (op == "subscribe") {
      for (const json& s : j.at("subscriptions")) {
        m.subscriptions.emplace_back(get_u32(s, "id"), get_u32(s, "channelId"));
      }
      m.op = ClientMessage::Op::kSubscribe;
    } else if (op == "unsubscribe") {
      for (const json& id : j.at("subscriptionIds")) {
        if (!id.is_number_unsigned()) throw std::invalid_argument("a subscription id is no id");
        m.ids.push_back(id.get<std::uint32_t>());
      }
      m.op = ClientMessage::Op::kUnsubscribe;
    } else if (op == "advertise") {
      for (const json& c : j.at("channels")) {
        ClientChannel channel;
        channel.id = get_u32(c, "id");
        channel.topic = c.at("topic").get<std::string>();
        channel.encoding = c.at("encoding").get<std::string>();
        channel.schema_name = c.value("schemaName", "");
        m.channels.push_back(channel);
      }
      m.op = ClientMessage::Op::kAdvertise;
    } else if (op == "unadvertise") {
      for (const json& id : j.at("channelIds")) {
        if (!id.is_number_unsigned()) throw std::invalid_argument("a channel id is no id");
        m.ids.push_back(id.get<std::uint32_t>());
      }
      m.op = ClientMessage::Op::kUnadvertise;
    } else {
      m.error = "unsupported op '" + op + "'";
    }
  } catch (const std::exception& e) {
    m = ClientMessage{};
    m.error = std::string("malformed message: ") + e.what();
  }
  return m;
}

ClientData parse_client_data(const std::uint8_t* data, std::size_t size) {
  ClientData d;
  if (size < 5) {
    d.error = "a binary message shorter than its 5-byte header";
    return d;
  }
  if (data[0] != 0x01) {
    d.error = "unsupported binary opcode " + std::to_string(data[0]);
    return d;
  }
  d.channel_id = static_cast<std::uint32_t>(data[1]) | static_cast<std::uint32_t>(data[2]) << 8 |
                 static_cast<std::uint32_t>(data[3]) << 16 |
                 static_cast<std::uint32_t>(data[4]) << 24;
  d.payload = data + 5;
  d.size = size - 5;
  d.valid = true;
  return d;
}

}  // namespace rovsim::foxglove
