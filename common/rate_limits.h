// Upper bounds on every configured rate: what a 2-core machine can honour
// (docs/configuration.md "Limits and bounds"). They are guards on the YAML, not tunables: a rate
// above its bound is refused at start with the key named, instead of a loop that overruns every
// tick.
#pragma once

namespace rovsim {

// One RK4 step costs 0.63 µs (docs/performance.md): 10 kHz is 0.6 % of a core, and 1e-4 s is
// far below every time constant of the vehicle.
constexpr double kMaxPhysicsHz = 10000.0;
// rovsim/state, and the loop that answers it (controller, allocator): each hop costs a DDS
// write and a wake-up (tens of µs); at 1 kHz the five processes still fit in two cores.
constexpr double kMaxStateHz = 1000.0;
constexpr double kMaxControlHz = 1000.0;      // controller and allocator rate_hz
constexpr double kMaxDisturbanceHz = 1000.0;  // rov_disturbance rate_hz
constexpr double kMaxDisplayHz = 30.0;        // rov_monitor display_hz: a terminal's refresh
// rov_monitor data_sharing_batch [s, wall]. Real time: a batch waits in the writers' pools,
// which hold 1024 samples (5 s at 200 Hz). Lockstep: at 50x real time 20 ms of wall time is 1 s
// of sim time, the plant's default lockstep.recorder_lead_s; a longer batch would hold the plant.
constexpr double kMaxRecordBatchS = 0.1;
constexpr double kMaxLockstepRecordBatchS = 0.02;

}  // namespace rovsim
