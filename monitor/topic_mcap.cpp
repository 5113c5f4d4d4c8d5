#include "monitor/topic_mcap.h"

#include "idl/idl_schema.h"

namespace rovsim {

TopicMcap::TopicMcap(const std::string& path) : writer_(path) {}

int TopicMcap::add_topic(const std::string& topic, const std::string& type_name) {
  const std::uint16_t schema =
      writer_.add_schema(idl_schema_name(type_name), "omgidl", idl_schema(type_name));
  channels_.push_back(writer_.add_channel(schema, topic, "cdr"));
  return static_cast<int>(channels_.size()) - 1;
}

}  // namespace rovsim
