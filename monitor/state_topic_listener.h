// The vehicles on a domain, found live: the vehicle ids of the state topics that DDS discovery
// shows (common/topic_names.h naming; vehicle_roster.h). DDS threads add, any thread reads.
// Used by rov_monitor vehicles and rov_foxglove.
#pragma once

#include <cstdint>
#include <mutex>
#include <set>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "monitor/vehicle_roster.h"

namespace rovsim {

class StateTopicListener : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit StateTopicListener(bool ros2_names) : ros2_names_(ros2_names) {}
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    if (const auto vehicle =
            vehicle_of_state_topic(info.info.topicName().to_string(), ros2_names_)) {
      std::lock_guard<std::mutex> lock(mutex_);
      vehicles_.insert(*vehicle);
    }
  }
  std::set<std::uint32_t> vehicles() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return vehicles_;
  }

 private:
  const bool ros2_names_;
  mutable std::mutex mutex_;
  std::set<std::uint32_t> vehicles_;
};

}  // namespace rovsim
