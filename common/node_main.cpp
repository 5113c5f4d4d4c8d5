#include "common/node_main.h"

#include <cstdio>
#include <exception>

#include "common/log.h"

namespace rovsim {

const char* to_string(ClockMode mode) {
  return mode == ClockMode::kLockstep ? "lockstep" : "realtime";
}

int node_main(int argc, char** argv, const NodeSpec& spec) {
  ShutdownSignal& shutdown = ShutdownSignal::install();
  set_log_name(spec.name);

  CLI::App app{spec.name + ": " + spec.description};
  std::string config_path;
  std::optional<int> domain;
  std::optional<int> vehicle;
  std::optional<std::string> clock;
  app.add_option("--config", config_path, "YAML file of this process (see config/)")->required();
  app.add_option("--domain", domain, "DDS domain id, overrides dds.domain_id")
      ->check(CLI::Range(0, 232));
  app.add_option("--vehicle", vehicle, "vehicle id (the topics' key), overrides dds.vehicle_id")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--clock", clock, "realtime or lockstep, overrides the clock key")
      ->check(CLI::IsMember({"realtime", "lockstep"}));
  if (spec.add_options) spec.add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kConfigErrorExitCode;
  }

  try {
    ConfigNode config = ConfigNode::load_file(config_path);
    const std::string clock_key = config.get_choice("clock", "realtime", {"realtime", "lockstep"});
    const std::string clock_name = clock.value_or(clock_key);
    NodeContext context{spec.name, config, DdsSettings::from_config(config.section("dds")),
                        clock_name == "lockstep" ? ClockMode::kLockstep : ClockMode::kRealtime,
                        shutdown};
    context.dds.keep_all_writers = context.clock == ClockMode::kLockstep;
    if (domain) context.dds.domain_id = *domain;
    if (vehicle) context.dds.vehicle_id = static_cast<std::uint32_t>(*vehicle);
    return spec.run(context);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s: %s\n", spec.name.c_str(), e.what());
    return kConfigErrorExitCode;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", spec.name.c_str(), e.what());
    return 1;
  }
}

}  // namespace rovsim
