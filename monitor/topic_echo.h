// rov_monitor echo TOPIC: the table of topics it can print, one entry per topic.
//
// Adding a topic type is one entry in echo_topics() (topic_echo.cpp) and a describe() overload
// that lists its fields.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/dds_participant.h"
#include "common/node_main.h"
#include "common/topics.h"
#include "monitor/sample_text.h"

namespace rovsim {

struct EchoTopic {
  std::string short_name;  // "state"
  std::string dds_name;    // "rovsim/state"
  std::string type_name;   // "rovsim::msg::VehicleState", as registered
  // Reads the topic on `participant` and hands every sample, as text, to `print` (on a DDS
  // thread). The reader lives as long as the returned handle.
  std::function<std::shared_ptr<void>(DdsParticipant& participant,
                                      std::function<void(const std::string&)> print)>
      subscribe;
};

const std::vector<EchoTopic>& echo_topics();
// By short or DDS name; nullptr if neither.
const EchoTopic* find_echo_topic(const std::string& name);
// "state, wrench_cmd, … (or their DDS names rovsim/state, …)" for error messages.
std::string accepted_echo_topics();

// The fields of each topic type, in IDL order.
void describe(const msg::VehicleState& s, SampleText& text);
void describe(const msg::WrenchCommand& s, SampleText& text);
void describe(const msg::ThrusterCommand& s, SampleText& text);
void describe(const msg::Disturbance& s, SampleText& text);
void describe(const msg::ControllerStatus& s, SampleText& text);
void describe(const msg::DisturbanceCommand& s, SampleText& text);
void describe(const msg::DisturbanceActive& s, SampleText& text);
void describe(const msg::ControllerCommand& s, SampleText& text);
void describe(const msg::RecorderProgress& s, SampleText& text);
void describe(const msg::DvlSample& s, SampleText& text);
void describe(const msg::DepthSample& s, SampleText& text);
void describe(const msg::AhrsSample& s, SampleText& text);
void describe(const msg::UsblSample& s, SampleText& text);
void describe(const msg::NavState& s, SampleText& text);
void describe(const msg::SensorCommand& s, SampleText& text);
void describe(const msg::SeabedContact& s, SampleText& text);
void describe(const msg::AltimeterSample& s, SampleText& text);
void describe(const msg::Tether& s, SampleText& text);

struct EchoOptions {
  std::string topic;
  int count = 0;  // exit after this many samples; 0: until Ctrl-C
};

// Adds TOPIC and --count to the `echo` subcommand.
void add_echo_options(CLI::App& app, EchoOptions& options);
// Prints samples until --count or a stop; 0.
int run_echo(NodeContext& node, const EchoOptions& options);

}  // namespace rovsim
