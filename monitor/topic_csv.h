// One CSV file per topic: a header row, then every sample as it arrives (monitor --csv DIR).
#pragma once

#include <cstdio>
#include <memory>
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
  void open(const std::string& dir, const std::string& name, const std::string& header);
  bool is_open() const { return file_ != nullptr; }

  void write(const msg::VehicleState& s);
  void write(const msg::WrenchCommand& s);
  void write(const msg::ThrusterCommand& s);
  void write(const msg::Disturbance& s);
  void write(const msg::ControllerStatus& s);
  // The sensing topics (issue 21). nav_state: η̂, ν̂, b̂_g and σ (the covariance's diagonal, √);
  // the full covariance is in the MCAP record.
  void write(const msg::DvlSample& s);
  void write(const msg::DepthSample& s);
  void write(const msg::AhrsSample& s);
  void write(const msg::UsblSample& s);
  void write(const msg::NavState& s);
  // The seabed (issue 29): the plant's contact with it.
  void write(const msg::SeabedContact& s);
  void write(const msg::AltimeterSample& s);
  // The tether (issue 30): the tensions and the force on the vehicle, then every node's x, y, z
  // (NED), node 0 at the top. Its header has the columns of `nodes` nodes (header_tether).
  void write(const msg::Tether& s);

  // The per-thruster columns (f1..fN, sat1..satN) are the vehicle's `thrusters`.
  static std::string header_state(int thrusters);
  static std::string header_wrench();
  static std::string header_thrust(int thrusters);
  static std::string header_disturbance();
  static std::string header_status();
  static std::string header_dvl();
  static std::string header_depth();
  static std::string header_ahrs();
  static std::string header_usbl();
  static std::string header_nav_state();
  static std::string header_seabed_contact();
  static std::string header_altimeter();
  static std::string header_tether(int nodes);

 private:
  static constexpr std::size_t kBufferBytes = 1 << 16;
  std::FILE* file_ = nullptr;
  std::unique_ptr<char[]> buffer_;  // file_'s, freed after it is closed
};

}  // namespace rovsim
