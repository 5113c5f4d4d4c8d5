// The one place where the injection topics' generated types meet the library types
// (STYLE.md rule 5): rov_disturbance, rov_inject and rov_foxglove all convert through here.
#pragma once

#include "common/topics.h"
#include "disturbance/injection_state.h"

namespace rovsim {

msg::DisturbancePreset preset_to_msg(DisturbancePreset preset);
DisturbancePreset preset_from_msg(msg::DisturbancePreset preset);

// Fills the command fields (not the header, not command_id).
void to_msg(const InjectionCommand& command, msg::DisturbanceCommand& out);
InjectionCommand from_msg(const msg::DisturbanceCommand& command);

// Fills the state fields at sim time t (not the header's seq / vehicle / wall time, nor the
// last_command_* fields).
void to_msg(const ActiveDisturbance& active, double t, msg::DisturbanceActive& out);
ActiveDisturbance from_msg(const msg::DisturbanceActive& active);

}  // namespace rovsim
