// What DDS built-in discovery has told one participant about its domain (rov_monitor list):
// the other participants, and every writer and reader with its topic and type, ours or not.
// Fed from the DomainParticipantListener callbacks by the node; plain strings, no DDS here.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace rovsim {

struct DiscoveredParticipant {
  std::string name;    // participant name ("" if the vendor sends none)
  std::string vendor;  // e.g. "eProsima Fast DDS"
};

struct DiscoveredEndpoint {
  std::string participant;  // GUID prefix of the participant that owns it
  std::string topic;
  std::string type;
  bool writer = false;  // writer (publishes) or reader (subscribes)
};

// One topic name with one type; a name seen with two types is two TopicUse entries.
struct TopicUse {
  std::string topic;
  std::string type;
  std::vector<std::string> publishers;   // participant labels, sorted, each once
  std::vector<std::string> subscribers;  // likewise
};

class DiscoveryGraph {
 public:
  // Discovered or changed (a later call updates the name).
  void participant_seen(const std::string& guid_prefix, const DiscoveredParticipant& p);
  // Removed or dropped: forgets it and its endpoints.
  void participant_lost(const std::string& guid_prefix);
  void endpoint_seen(const std::string& guid, const DiscoveredEndpoint& e);
  void endpoint_lost(const std::string& guid);

  const std::map<std::string, DiscoveredParticipant>& participants() const { return participants_; }
  // Sorted by topic name, then type.
  std::vector<TopicUse> topics() const;
  // The participant's name, or its GUID prefix when it has no name or is not (yet) known.
  std::string label(const std::string& guid_prefix) const;

 private:
  std::map<std::string, DiscoveredParticipant> participants_;  // by GUID prefix
  std::map<std::string, DiscoveredEndpoint> endpoints_;        // by endpoint GUID
};

// "eProsima Fast DDS", "Eclipse Cyclone DDS", … or "vendor 01.xx" for one not listed.
std::string dds_vendor_name(unsigned char high, unsigned char low);

// The listing rov_monitor list prints:
//   participants (2):
//     01.0f.…  rov_plant  [eProsima Fast DDS]
//   topics (1):
//     rovsim/state  (rovsim::msg::VehicleState)
//       publishers:  rov_plant
//       subscribers: rov_monitor
std::string render_discovery(const DiscoveryGraph& graph);

}  // namespace rovsim
