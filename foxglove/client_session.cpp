#include "foxglove/client_session.h"

#include <algorithm>

namespace rovsim::foxglove {

bool ClientSession::subscribe(std::uint32_t subscription, std::uint32_t channel) {
  if (!channel_of_.emplace(subscription, channel).second) return false;
  subscriptions_[channel].push_back(subscription);
  return true;
}

bool ClientSession::unsubscribe(std::uint32_t subscription) {
  const auto it = channel_of_.find(subscription);
  if (it == channel_of_.end()) return false;
  std::vector<std::uint32_t>& list = subscriptions_[it->second];
  list.erase(std::remove(list.begin(), list.end(), subscription), list.end());
  if (list.empty()) subscriptions_.erase(it->second);
  channel_of_.erase(it);
  return true;
}

const std::vector<std::uint32_t>& ClientSession::subscriptions_of(std::uint32_t channel) const {
  static const std::vector<std::uint32_t> kNone;
  const auto it = subscriptions_.find(channel);
  return it == subscriptions_.end() ? kNone : it->second;
}

std::optional<ClientChannel> ClientSession::client_channel(std::uint32_t id) const {
  const auto it = client_channels_.find(id);
  if (it == client_channels_.end()) return std::nullopt;
  return it->second;
}

}  // namespace rovsim::foxglove
