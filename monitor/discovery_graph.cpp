#include "monitor/discovery_graph.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace rovsim {

void DiscoveryGraph::participant_seen(const std::string& guid_prefix,
                                      const DiscoveredParticipant& p) {
  participants_[guid_prefix] = p;
}

void DiscoveryGraph::participant_lost(const std::string& guid_prefix) {
  participants_.erase(guid_prefix);
  for (auto it = endpoints_.begin(); it != endpoints_.end();) {
    it = it->second.participant == guid_prefix ? endpoints_.erase(it) : std::next(it);
  }
}

void DiscoveryGraph::endpoint_seen(const std::string& guid, const DiscoveredEndpoint& e) {
  endpoints_[guid] = e;
}

void DiscoveryGraph::endpoint_lost(const std::string& guid) {
  endpoints_.erase(guid);
}

std::string DiscoveryGraph::label(const std::string& guid_prefix) const {
  const auto it = participants_.find(guid_prefix);
  if (it == participants_.end() || it->second.name.empty()) return guid_prefix;
  return it->second.name;
}

std::vector<TopicUse> DiscoveryGraph::topics() const {
  struct Sides {
    std::set<std::string> publishers, subscribers;
  };
  std::map<std::pair<std::string, std::string>, Sides> by_topic;
  for (const auto& [guid, e] : endpoints_) {
    Sides& sides = by_topic[{e.topic, e.type}];
    (e.writer ? sides.publishers : sides.subscribers).insert(label(e.participant));
  }
  std::vector<TopicUse> out;
  for (const auto& [key, sides] : by_topic) {
    out.push_back(TopicUse{key.first,
                           key.second,
                           {sides.publishers.begin(), sides.publishers.end()},
                           {sides.subscribers.begin(), sides.subscribers.end()}});
  }
  return out;
}

std::string dds_vendor_name(unsigned char high, unsigned char low) {
  // The vendor ids of the OMG DDSI-RTPS vendor list that one meets in robotics.
  if (high == 0x01) {
    switch (low) {
      case 0x01:
        return "RTI Connext DDS";
      case 0x03:
        return "OpenDDS";
      case 0x0f:
        return "eProsima Fast DDS";
      case 0x10:
        return "Eclipse Cyclone DDS";
      default:
        break;
    }
  }
  char text[32];
  std::snprintf(text, sizeof(text), "vendor %02x.%02x", high, low);
  return text;
}

namespace {

std::string join(const std::vector<std::string>& items) {
  if (items.empty()) return "-";
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

}  // namespace

std::string render_discovery(const DiscoveryGraph& graph) {
  std::string out = "participants (" + std::to_string(graph.participants().size()) + "):\n";
  for (const auto& [prefix, p] : graph.participants()) {
    out +=
        "  " + prefix + "  " + (p.name.empty() ? "(no name)" : p.name) + "  [" + p.vendor + "]\n";
  }
  const std::vector<TopicUse> topics = graph.topics();
  out += "topics (" + std::to_string(topics.size()) + "):\n";
  for (const auto& t : topics) {
    out += "  " + t.topic + "  (" + t.type + ")\n";
    out += "    publishers:  " + join(t.publishers) + "\n";
    out += "    subscribers: " + join(t.subscribers) + "\n";
  }
  return out;
}

}  // namespace rovsim
