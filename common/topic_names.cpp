#include "common/topic_names.h"

namespace rovsim {

namespace {
constexpr const char* kRoot = "rovsim/";
}  // namespace

std::string wire_topic_name(const std::string& topic, std::uint32_t vehicle_id, bool ros2_names) {
  std::string name = topic;
  const std::string root = kRoot;
  if (vehicle_id != 1 && name.compare(0, root.size(), root) == 0) {
    name = root + "rov" + std::to_string(vehicle_id) + "/" + name.substr(root.size());
  }
  return ros2_names ? "rt/" + name : name;
}

std::string ros2_type_name(const std::string& dds_type_name) {
  const std::string module = "rovsim::msg::";
  if (dds_type_name.compare(0, module.size(), module) != 0) return dds_type_name;
  return "rovsim_msgs::msg::dds_::" + dds_type_name.substr(module.size()) + "_";
}

}  // namespace rovsim
