#include "foxglove/client_command.h"

#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

namespace rovsim::foxglove {

ClientCommand parse_client_command(InjectRequest::Target target, const std::uint8_t* payload,
                                   std::size_t size) {
  ClientCommand out;
  std::string words_text;
  try {
    const nlohmann::json j = nlohmann::json::parse(reinterpret_cast<const char*>(payload),
                                                   reinterpret_cast<const char*>(payload) + size);
    words_text = j.at("command").get<std::string>();
  } catch (const std::exception& e) {
    out.error = std::string("expected JSON {\"command\": \"preset medium\"}: ") + e.what();
    return out;
  }
  std::istringstream in(words_text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  const InjectParse parsed = parse_inject_command(words);
  if (!parsed.request) {
    out.error = parsed.help ? "help is rov_inject's; send a command" : parsed.error;
    return out;
  }
  if (parsed.request->target != target) {
    out.error = "'" + words_text + "' is a " +
                (parsed.request->target == InjectRequest::Target::kDisturbance
                     ? "disturbance command: publish it on rovsim/disturbance_cmd"
                     : "steering command: publish it on rovsim/controller_cmd");
    return out;
  }
  out.request = parsed.request;
  return out;
}

const char* inject_command_schema() {
  return R"json({
  "title": "rovsim.InjectCommand",
  "description": "One rov_inject command, its words as rov_inject takes them: preset none|small|medium|large, scale F, force FX FY FZ [--moment MX MY MZ] [--frame body|ned] [--for S] [--pulse], current SPEED DIR_DEG, current model, thruster N fail|restore|efficiency E, clear (on disturbance_cmd); hold, waypoint X Y Z PSI_DEG, spiral, law asm|smc (on controller_cmd)",
  "type": "object",
  "properties": {"command": {"type": "string", "description": "e.g. preset medium"}},
  "required": ["command"]
})json";
}

}  // namespace rovsim::foxglove
