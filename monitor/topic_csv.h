// One CSV file per topic: a header row, then every sample as it arrives (monitor --csv DIR).
#pragma once

#include <cstdio>
#include <string>

#include "common/topics.h"

namespace rovsim {

class TopicCsv {
 public:
  TopicCsv() = default;
  ~TopicCsv();
  TopicCsv(const TopicCsv&) = delete;
  TopicCsv& operator=(const TopicCsv&) = delete;

  // Creates DIR/NAME.csv with the header of that topic's type; throws on failure.
  void open(const std::string& dir, const std::string& name, const char* header);
  bool is_open() const { return file_ != nullptr; }

  void write(const msg::VehicleState& s);
  void write(const msg::WrenchCommand& s);
  void write(const msg::ThrusterCommand& s);
  void write(const msg::Disturbance& s);
  void write(const msg::ControllerStatus& s);

  static const char* header_state();
  static const char* header_wrench();
  static const char* header_thrust();
  static const char* header_disturbance();
  static const char* header_status();

 private:
  std::FILE* file_ = nullptr;
};

}  // namespace rovsim
