// The Foxglove WebSocket protocol, foxglove.websocket.v1 (its public specification;
// /work/shared/FOXGLOVE-NOTES.md): the server's JSON messages, its binary frames, and the
// client's messages parsed. No networking and no DDS here; foxglove/ws_server.h sends and
// receives what these build and parse.
//
//   server → client, text:   serverInfo (first), advertise, unadvertise, status
//   server → client, binary: 0x01 | u32 subscription id | u64 log time [ns] | payload
//                            (little-endian; the id is the client's subscription id)
//   client → server, text:   subscribe, unsubscribe, advertise (clientPublish), unadvertise
//   client → server, binary: 0x01 | u32 client channel id | payload (clientPublish)
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rovsim::foxglove {

constexpr const char* kSubprotocol = "foxglove.websocket.v1";

// One channel the server offers.
struct Channel {
  std::uint32_t id = 0;
  std::string topic;            // "rovsim/state", "rovsim/rov2/state", "rov1/scene"
  std::string encoding;         // "cdr" or "json"
  std::string schema_name;      // "rovsim::msg::VehicleState", "foxglove.SceneUpdate"
  std::string schema;           // the schema's text (IDL, or a JSON schema)
  std::string schema_encoding;  // "omgidl" or "jsonschema"
};

// serverInfo: `capabilities` e.g. {"clientPublish"}; `supported_encodings`: what clientPublish
// accepts.
std::string server_info_json(const std::string& name, const std::vector<std::string>& capabilities,
                             const std::vector<std::string>& supported_encodings,
                             const std::string& session_id);
std::string advertise_json(const std::vector<Channel>& channels);
std::string unadvertise_json(const std::vector<std::uint32_t>& channel_ids);
enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };
std::string status_json(StatusLevel level, const std::string& message);

// The binary message-data frame, written into `out` (resized; its capacity is reused).
void message_data_frame(std::uint32_t subscription_id, std::uint64_t log_time_ns,
                        const std::uint8_t* payload, std::size_t size, std::string& out);
constexpr std::size_t kMessageDataHeaderBytes = 1 + 4 + 8;

// A client's channel for clientPublish (its advertise).
struct ClientChannel {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;     // "json" is what this server accepts
  std::string schema_name;  // may be empty
};

// One text message from a client, parsed.
struct ClientMessage {
  enum class Op { kSubscribe, kUnsubscribe, kAdvertise, kUnadvertise, kInvalid };
  Op op = Op::kInvalid;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> subscriptions;  // (subscription, channel)
  std::vector<std::uint32_t> ids;       // unsubscribe: subscription ids; unadvertise: channels
  std::vector<ClientChannel> channels;  // advertise
  std::string error;                    // kInvalid: why
};
ClientMessage parse_client_message(const std::string& text);

// A binary message from a client: clientPublish data on one of its channels.
struct ClientData {
  bool valid = false;
  std::uint32_t channel_id = 0;
  const std::uint8_t* payload = nullptr;
  std::size_t size = 0;
  std::string error;  // !valid: why
};
ClientData parse_client_data(const std::uint8_t* data, std::size_t size);

}  // namespace rovsim::foxglove
