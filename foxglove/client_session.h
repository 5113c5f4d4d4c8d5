// What one connected client asked for: its subscriptions (its subscription id → one of the
// server's channels) and the channels it advertised for clientPublish. Fed with the client's
// parsed messages (ws_protocol.h); answers which subscriptions a channel's message goes to.
// No networking here; the server holds one per connection under that connection's lock.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "foxglove/ws_protocol.h"

namespace rovsim::foxglove {

class ClientSession {
 public:
  // Applies a parsed client message. `channel_exists` tells whether a server channel id is
  // offered. Returns the problems to report to the client as status warnings (a subscription
  // to an unknown channel, an id already in use, an unknown subscription); the rest applies.
  template <typename ChannelExists>
  std::vector<std::string> apply(const ClientMessage& m, ChannelExists channel_exists) {
    std::vector<std::string> problems;
    switch (m.op) {
      case ClientMessage::Op::kSubscribe:
        for (const auto& [subscription, channel] : m.subscriptions) {
          if (!channel_exists(channel)) {
            problems.push_back("no channel " + std::to_string(channel));
          } else if (!subscribe(subscription, channel)) {
            problems.push_back("subscription id " + std::to_string(subscription) +
                               " is already in use");
          }
        }
        break;
      case ClientMessage::Op::kUnsubscribe:
        for (std::uint32_t subscription : m.ids) {
          if (!unsubscribe(subscription)) {
            problems.push_back("no subscription " + std::to_string(subscription));
          }
        }
        break;
      case ClientMessage::Op::kAdvertise:
        for (const ClientChannel& c : m.channels) client_channels_[c.id] = c;
        break;
      case ClientMessage::Op::kUnadvertise:
        for (std::uint32_t id : m.ids) client_channels_.erase(id);
        break;
      case ClientMessage::Op::kInvalid:
        problems.push_back(m.error);
        break;
    }
    return problems;
  }

  // false if the subscription id is taken (the protocol's ids are the client's to choose).
  bool subscribe(std::uint32_t subscription, std::uint32_t channel);
  bool unsubscribe(std::uint32_t subscription);
  // The client's subscriptions to `channel` (usually none or one).
  const std::vector<std::uint32_t>& subscriptions_of(std::uint32_t channel) const;
  std::size_t subscription_count() const { return channel_of_.size(); }

  // The channel the client advertised under `id`, if any.
  std::optional<ClientChannel> client_channel(std::uint32_t id) const;

 private:
  std::map<std::uint32_t, std::uint32_t> channel_of_;                  // subscription → channel
  std::map<std::uint32_t, std::vector<std::uint32_t>> subscriptions_;  // channel → subscriptions
  std::map<std::uint32_t, ClientChannel> client_channels_;
};

}  // namespace rovsim::foxglove
