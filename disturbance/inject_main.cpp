// rov_inject — one live command to a running loop, from a second terminal (issue 4).
//
//   rov_inject [--config FILE] [--domain N] [--vehicle V] [--secure DIR] [--no-wait] [--timeout S]
//              COMMAND …
//   rov_inject [options] --interactive      one command per line from stdin
//
//   out:  rovsim/disturbance_cmd  (DisturbanceCommand)  preset, scale, force, current, thruster,
//                                                       clear — to rov_disturbance
//         rovsim/controller_cmd   (ControllerCommand)   hold, waypoint, spiral, law — to
//                                                       rov_controller
//         rovsim/sensor_cmd       (SensorCommand)       sensor dvl_dropout, depth_bias,
//                                                       heading_jump, clear — to rov_sensors,
//                                                       which has no echo: done when delivered
//                                                       (acknowledged); it applies the fault at
//                                                       its next state and logs it
//   in:   rovsim/disturbance_active (DisturbanceActive)  the generator's echo (command_id)
//         rovsim/controller_status  (ControllerStatus)   the controller's echo (last_command_id)
//   keys: match_timeout_s, confirm_timeout_s, dds.* (config/paper/inject.yaml; the file is
//         optional)
//
// One binary for disturbance and steering commands: both are "operate the running loop" from
// the same terminal, with the same options, the same wait for an echo and one list of accepted
// forms; only the topic differs. Exit codes: 0 applied (or, with --no-wait, delivered);
// 1 nobody answered in time, or the receiver refused the command; 2 a bad command line or
// config, in which case nothing is sent (not even a DDS participant is created).
// A one-shot command pays for DDS discovery (0.2–0.55 s here); --interactive pays it once, and
// each further command is applied within a period of its receiver.
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>

#include <CLI/CLI.hpp>

#include "common/dds_security.h"
#include "common/latest.h"
#include "common/log.h"
#include "common/shutdown.h"
#include "common/topic_endpoints.h"
#include "disturbance/inject_command.h"
#include "disturbance/injection_msg.h"

using namespace rovsim;

namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point after(double seconds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// Until the command writer has a reader and, if we are to wait for the echo, the echo topic
// has delivered a first sample (so the echo of our command cannot be late).
template <typename Writer, typename Sample>
bool wait_for_match(Writer& writer, const Latest<Sample>& echo, bool need_echo, double timeout_s,
                    ShutdownSignal& shutdown) {
  const auto deadline = after(timeout_s);
  auto ready = [&] { return writer.matched() > 0 && (!need_echo || echo.updates() > 0); };
  while (!ready() && Clock::now() < deadline) {
    if (shutdown.wait_for(std::chrono::milliseconds(10))) return false;
  }
  return ready();
}

// Waits until `accept` likes the latest sample, or the deadline. Returns the sample.
template <typename Sample, typename Accept>
std::optional<Sample> wait_for(Latest<Sample>& latest, Clock::time_point deadline,
                               ShutdownSignal& shutdown, Accept accept) {
  std::uint64_t seen = 0;
  Sample sample;
  while (Clock::now() < deadline && !shutdown.requested()) {
    const auto slice = std::min(deadline, after(0.1));
    if (!latest.wait_beyond(seen, slice)) continue;
    seen = latest.updates();
    if (latest.get(sample) && accept(sample)) return sample;
  }
  return std::nullopt;
}

std::string where(const InjectSettings& s) {
  return "domain " + std::to_string(s.dds.domain_id) + ", vehicle " +
         std::to_string(s.dds.vehicle_id);
}

// A command topic's writer and the reader of its echo, created on first use and kept (in
// interactive mode the next command then needs no discovery).
template <typename CommandType, typename EchoType>
struct Link {
  using Echo = typename EchoType::type;
  Link(DdsParticipant& participant, const char* command_topic, const char* echo_topic)
      : reader(participant, echo_topic, TopicQos::kLatched, [this](const Echo& s) { echo.set(s); }),
        writer(participant, command_topic, TopicQos::kLatched) {}
  Latest<Echo> echo;
  // Created before the writer, so the echo of the first command cannot be missed; and
  // TRANSIENT_LOCAL, so the writer starts it off at once with its latest sample (a VOLATILE
  // reliable reader may wait for the writer's next heartbeat).
  TopicReader<EchoType> reader;
  TopicWriter<CommandType> writer;
  bool ready = false;  // matched (and, if waiting for echoes, heard from) once
};

// Sends commands over one participant; each send() prints what happened.
class Injector {
 public:
  Injector(const InjectSettings& settings, bool wait, ShutdownSignal& shutdown)
      : settings_(settings),
        wait_(wait),
        shutdown_(shutdown),
        participant_(settings.dds, "rov_inject") {}

  // 0: applied (or delivered, without waiting); 1: nobody answered or it was refused.
  int send(const InjectRequest& request) {
    switch (request.target) {
      case InjectRequest::Target::kDisturbance:
        return send_disturbance(request);
      case InjectRequest::Target::kController:
        return send_steering(request);
      case InjectRequest::Target::kSensors:
        return send_sensor(request);
    }
    return 1;
  }

 private:
  using DisturbanceLink = Link<msg::DisturbanceCommandPubSubType, msg::DisturbanceActivePubSubType>;
  using SteeringLink = Link<msg::ControllerCommandPubSubType, msg::ControllerStatusPubSubType>;

  template <typename L>
  bool connect(L& link, const char* receiver) {
    if (!link.ready) {
      link.ready =
          wait_for_match(link.writer, link.echo, wait_, settings_.match_timeout_s, shutdown_);
    }
    if (!link.ready) {
      std::fprintf(stderr, "rov_inject: no %s on %s within %.1f s: nothing sent\n", receiver,
                   where(settings_).c_str(), settings_.match_timeout_s);
      // The command topic matched, its echo did not: a loop whose types are unkeyed.
      if (link.writer.matched() > 0 && link.reader.matched() == 0 && !settings_.dds.data_sharing) {
        std::fprintf(stderr,
                     "rov_inject: (it hears commands but its echo does not match: with a "
                     "data-sharing loop, add --data-sharing)\n");
      }
    }
    return link.ready;
  }

  // Writes the command; true when the caller should go on to wait for the echo.
  template <typename L, typename Command>
  bool write(L& link, Command& command, const InjectRequest& request, std::uint64_t id,
             int& result) {
    command.command_id(id);
    command.sim_time(0.0);
    link.writer.write(command);
    std::printf("rov_inject: sent %s (command %llu) on %s\n", request.summary.c_str(),
                static_cast<unsigned long long>(id), where(settings_).c_str());
    std::fflush(stdout);
    if (wait_) return true;
    const bool acked = link.writer.wait_for_acknowledgments(settings_.confirm_timeout_s);
    if (!acked) std::fprintf(stderr, "rov_inject: not acknowledged in time (--no-wait)\n");
    result = acked ? 0 : 1;
    return false;
  }

  int send_disturbance(const InjectRequest& request) {
    if (!disturbance_) {
      disturbance_ = std::make_unique<DisturbanceLink>(participant_, topics::kDisturbanceCommand,
                                                       topics::kDisturbanceActive);
    }
    DisturbanceLink& link = *disturbance_;
    if (!connect(link, "rov_disturbance")) return 1;
    msg::DisturbanceCommand command;
    to_msg(request.disturbance, command);
    const std::uint64_t id = new_command_id();
    int result = 0;
    if (!write(link, command, request, id, result)) return result;

    std::size_t slot = 0;
    const auto echo = wait_for(link.echo, after(settings_.confirm_timeout_s), shutdown_,
                               [&](const msg::DisturbanceActive& s) {
                                 for (std::size_t i = 0; i < s.recent_command_ids().size(); ++i) {
                                   if (s.recent_command_ids()[i] == id) {
                                     slot = i;
                                     return true;
                                   }
                                 }
                                 return false;
                               });
    if (!echo) {
      std::fprintf(stderr,
                   "rov_inject: rov_disturbance did not confirm within %.1f s (is the plant "
                   "running? the generator applies commands at its samples)\n",
                   settings_.confirm_timeout_s);
      return 1;
    }
    const bool newest = echo->last_command_id() == id;
    if (echo->recent_command_results()[slot] != msg::COMMAND_APPLIED) {
      std::fprintf(stderr, "rov_inject: rov_disturbance refused the command%s%s\n",
                   newest ? ": " : "", newest ? echo->last_command_detail().c_str() : "");
      return 1;
    }
    std::printf("rov_inject: applied at t = %.3f s: %s\nnow active:\n%s\n",
                newest ? echo->last_command_time() : echo->sim_time(),
                newest ? echo->last_command_detail().c_str() : request.summary.c_str(),
                describe(from_msg(*echo), echo->sim_time()).c_str());
    std::fflush(stdout);
    return 0;
  }

  int send_steering(const InjectRequest& request) {
    if (!steering_) {
      steering_ = std::make_unique<SteeringLink>(participant_, topics::kControllerCommand,
                                                 topics::kControllerStatus);
    }
    SteeringLink& link = *steering_;
    if (!connect(link, "rov_controller")) return 1;
    msg::ControllerCommand command;
    to_msg(request.steering, command);
    const std::uint64_t id = new_command_id();
    int result = 0;
    if (!write(link, command, request, id, result)) return result;

    const auto echo =
        wait_for(link.echo, after(settings_.confirm_timeout_s), shutdown_,
                 [&](const msg::ControllerStatus& s) { return s.last_command_id() == id; });
    if (!echo) {
      std::fprintf(stderr,
                   "rov_inject: rov_controller did not confirm within %.1f s (is the plant "
                   "running? the controller applies commands at the states it answers)\n",
                   settings_.confirm_timeout_s);
      return 1;
    }
    const auto& target = echo->reference_target();
    std::printf(
        "rov_inject: applied at t = %.3f s: %s\nnow: law %s (transfer %.0f %%), reference %s "
        "(move %.0f %%), target x %.2f y %.2f z %.2f m, heading %.1f deg\n",
        echo->sim_time(), request.summary.c_str(), echo->law() == msg::LAW_SMC ? "smc" : "asm",
        100.0 * echo->law_transfer(), reference_name(echo->reference()),
        100.0 * echo->reference_transfer(), target[0], target[1], target[2],
        target[5] * 180.0 / M_PI);
    std::fflush(stdout);
    return 0;
  }

  // rov_sensors has no echo topic: the command is done when its reader has acknowledged it.
  int send_sensor(const InjectRequest& request) {
    if (!sensor_writer_) {
      sensor_writer_ = std::make_unique<TopicWriter<msg::SensorCommandPubSubType>>(
          participant_, topics::kSensorCommand, TopicQos::kLatched);
    }
    auto& writer = *sensor_writer_;
    const auto deadline = after(settings_.match_timeout_s);
    while (writer.matched() == 0 && Clock::now() < deadline) {
      if (shutdown_.wait_for(std::chrono::milliseconds(10))) return 1;
    }
    if (writer.matched() == 0) {
      std::fprintf(stderr, "rov_inject: no rov_sensors on %s within %.1f s: nothing sent\n",
                   where(settings_).c_str(), settings_.match_timeout_s);
      return 1;
    }
    msg::SensorCommand command;
    const SensorFaultRequest& r = request.sensor;
    switch (r.kind) {
      case SensorFaultKind::kDvlDropout:
        command.kind(msg::SENSOR_CMD_DVL_DROPOUT);
        command.duration_s(r.value);
        break;
      case SensorFaultKind::kDepthBias:
        command.kind(msg::SENSOR_CMD_DEPTH_BIAS);
        command.depth_bias_m(r.value);
        break;
      case SensorFaultKind::kHeadingJump:
        command.kind(msg::SENSOR_CMD_HEADING_JUMP);
        command.heading_jump_deg(r.value);
        break;
      case SensorFaultKind::kClear:
        command.kind(msg::SENSOR_CMD_CLEAR);
        break;
    }
    command.apply_at_s(r.apply_at_s);
    const std::uint64_t id = new_command_id();
    command.command_id(id);
    command.sim_time(0.0);
    writer.write(command);
    std::printf("rov_inject: sent %s (command %llu) on %s\n", request.summary.c_str(),
                static_cast<unsigned long long>(id), where(settings_).c_str());
    const bool acked = writer.wait_for_acknowledgments(settings_.confirm_timeout_s);
    if (!acked) {
      std::fprintf(stderr, "rov_inject: rov_sensors did not acknowledge within %.1f s\n",
                   settings_.confirm_timeout_s);
      return 1;
    }
    std::printf("rov_inject: delivered; rov_sensors applies it at %s\n",
                r.apply_at_s > 0.0 ? "that sim time" : "its next state");
    std::fflush(stdout);
    return 0;
  }

  const InjectSettings& settings_;
  bool wait_;
  ShutdownSignal& shutdown_;
  DdsParticipant participant_;
  std::unique_ptr<TopicWriter<msg::SensorCommandPubSubType>> sensor_writer_;
  std::unique_ptr<DisturbanceLink> disturbance_;
  std::unique_ptr<SteeringLink> steering_;
};

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

// --interactive: one command per line from stdin until EOF, `quit` or Ctrl-C. A bad line says
// what is wrong and sends nothing; the session goes on.
int interactive(Injector& injector, const InjectSettings& settings, ShutdownSignal& shutdown) {
  const bool tty = isatty(STDIN_FILENO);
  std::printf("rov_inject: on %s, one command per line ('help' lists them, Ctrl-D ends)\n",
              where(settings).c_str());
  int failures = 0;
  while (!shutdown.requested()) {
    if (tty) std::printf("> ");
    std::fflush(stdout);
    pollfd input{STDIN_FILENO, POLLIN, 0};
    while (!shutdown.requested() && poll(&input, 1, 100) == 0) {
    }
    std::string line;
    if (shutdown.requested() || !std::getline(std::cin, line)) break;
    const std::vector<std::string> words = split_words(line);
    if (words.empty() || words[0][0] == '#') continue;
    if (words[0] == "quit" || words[0] == "exit") break;
    const InjectParse parsed = parse_inject_command(words);
    if (parsed.help) {
      std::printf("%s", inject_usage());
    } else if (!parsed.request) {
      std::printf("rov_inject: %s (nothing sent; 'help' lists the commands)\n",
                  parsed.error.c_str());
    } else if (injector.send(*parsed.request) != 0) {
      ++failures;
    }
  }
  if (tty) std::printf("\n");
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  ShutdownSignal& shutdown = ShutdownSignal::install();
  set_log_name("rov_inject");

  CLI::App app{
      "rov_inject [OPTIONS] COMMAND [ARGS...]: live commands to a running rovsim loop "
      "(disturbance, thruster faults, steering)"};
  std::string config_path;
  std::optional<int> domain;
  std::optional<int> vehicle;
  std::optional<double> timeout;
  std::optional<std::string> secure;
  bool ros2 = false;
  bool data_sharing = false;
  bool no_wait = false;
  app.add_option("--config", config_path, "YAML file (config/paper/inject.yaml; optional)");
  app.add_option("--domain", domain, "DDS domain id, overrides dds.domain_id")
      ->check(CLI::Range(0, 232));
  app.add_option("--vehicle", vehicle,
                 "vehicle id (its topics: rovsim/rov<N>/... but for 1), overrides dds.vehicle_id")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--ros2", ros2, "ROS 2 topic and type names (rt/rovsim/...), sets dds.ros2_names");
  app.add_flag("--data-sharing", data_sharing,
               "the loop shares memory (its types unkeyed), sets dds.data_sharing");
  app.add_option("--secure", secure,
                 "DDS Security folder (scripts/secure-setup), overrides dds.security.dir");
  bool interactive_mode = false;
  app.add_flag("--no-wait", no_wait, "do not wait for the receiver to confirm the command");
  app.add_flag("-i,--interactive", interactive_mode,
               "read one command per line from stdin, over one DDS participant (no discovery "
               "per command)");
  app.add_option("--timeout", timeout, "seconds to wait for the confirmation (confirm_timeout_s)")
      ->check(CLI::PositiveNumber);
  app.prefix_command();  // everything from the first command word on is the command
  app.footer(inject_usage());
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    std::fprintf(stderr, "%s", inject_usage());
    return kConfigErrorExitCode;
  }

  const std::vector<std::string> words = app.remaining();
  const InjectParse parsed = parse_inject_command(words);
  if (parsed.help) {
    std::printf("%s", app.help().c_str());
    return 0;
  }
  if (interactive_mode && !words.empty()) {
    std::fprintf(stderr, "rov_inject: give either a command or --interactive, not both\n%s",
                 inject_usage());
    return kConfigErrorExitCode;
  }
  if (!interactive_mode && !parsed.request) {
    std::fprintf(stderr, "rov_inject: %s\n%s", parsed.error.c_str(), inject_usage());
    return kConfigErrorExitCode;
  }

  InjectSettings settings;
  try {
    if (!config_path.empty()) {
      settings = InjectSettings::from_config(ConfigNode::load_file(config_path));
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "rov_inject: %s\n", e.what());
    return kConfigErrorExitCode;
  }
  if (domain) settings.dds.domain_id = *domain;
  if (vehicle) settings.dds.vehicle_id = static_cast<std::uint32_t>(*vehicle);
  if (ros2) settings.dds.ros2_names = true;
  if (data_sharing) settings.dds.data_sharing = true;
  if (timeout) settings.confirm_timeout_s = *timeout;

  try {
    apply_secure_option(settings.dds, secure, "rov_inject");
    Injector injector(settings, !no_wait, shutdown);
    if (interactive_mode) return interactive(injector, settings, shutdown);
    return injector.send(*parsed.request);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "rov_inject: %s\n", e.what());
    return kConfigErrorExitCode;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rov_inject: %s\n", e.what());
    return 1;
  }
}
