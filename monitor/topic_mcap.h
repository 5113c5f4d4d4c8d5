// The monitor's record as one MCAP file (rov_monitor --mcap FILE, issue 20): a channel per
// recorded topic, message encoding cdr, its schema the project's own IDL (schema encoding omgidl,
// idl/idl_schema.h), every sample that the CSV record holds, at the same call. Log time is the
// sample's sim time (a lockstep record then plays back at the speed of the run it simulated);
// publish time is its source_time_ns (the wall clock at publish). Payloads are the samples
// serialized by their Fast DDS type, as they travel on the wire (encapsulation header
// 00 01 00 00 first). The file is chunked, indexed and closed with its summary when the
// monitor stops (mcap/mcap_writer.h).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "common/topics.h"
#include "mcap/mcap_writer.h"

namespace rovsim {

class TopicMcap {
 public:
  // Creates `path` (throws std::runtime_error naming it on failure).
  explicit TopicMcap(const std::string& path);

  // A channel for `topic` (its name on the wire) of IDL type `type_name` ("VehicleState");
  // returns its index for write().
  int add_topic(const std::string& topic, const std::string& type_name);

  // Channel `channel` (add_topic's index) gets `sample`.
  void write(int channel, const msg::VehicleState& s) {
    put<msg::VehicleStatePubSubType>(channel, s);
  }
  void write(int channel, const msg::WrenchCommand& s) {
    put<msg::WrenchCommandPubSubType>(channel, s);
  }
  void write(int channel, const msg::ThrusterCommand& s) {
    put<msg::ThrusterCommandPubSubType>(channel, s);
  }
  void write(int channel, const msg::Disturbance& s) {
    put<msg::DisturbancePubSubType>(channel, s);
  }
  void write(int channel, const msg::ControllerStatus& s) {
    put<msg::ControllerStatusPubSubType>(channel, s);
  }
  void write(int channel, const msg::DvlSample& s) { put<msg::DvlSamplePubSubType>(channel, s); }
  void write(int channel, const msg::DepthSample& s) {
    put<msg::DepthSamplePubSubType>(channel, s);
  }
  void write(int channel, const msg::AhrsSample& s) { put<msg::AhrsSamplePubSubType>(channel, s); }
  void write(int channel, const msg::UsblSample& s) { put<msg::UsblSamplePubSubType>(channel, s); }
  void write(int channel, const msg::NavState& s) { put<msg::NavStatePubSubType>(channel, s); }
  void write(int channel, const msg::AltimeterSample& s) {
    put<msg::AltimeterSamplePubSubType>(channel, s);
  }
  void write(int channel, const msg::SeabedContact& s) {
    put<msg::SeabedContactPubSubType>(channel, s);
  }
  void write(int channel, const msg::Tether& s) { put<msg::TetherPubSubType>(channel, s); }

  void close() { writer_.close(); }

 private:
  template <typename PubSubType>
  void put(int channel, const typename PubSubType::type& sample) {
    PubSubType type;
    const std::uint32_t size =
        type.getSerializedSizeProvider(const_cast<typename PubSubType::type*>(&sample))();
    if (payload_.max_size < size) payload_.reserve(size);
    payload_.length = 0;
    payload_.pos = 0;
    if (!type.serialize(const_cast<typename PubSubType::type*>(&sample), &payload_)) return;
    writer_.write(channels_[channel], static_cast<std::uint32_t>(sample.seq()),
                  static_cast<std::uint64_t>(sample.sim_time() * 1e9 + 0.5),
                  static_cast<std::uint64_t>(sample.source_time_ns()), payload_.data,
                  payload_.length);
  }

  McapWriter writer_;
  std::vector<std::uint16_t> channels_;
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
};

}  // namespace rovsim
