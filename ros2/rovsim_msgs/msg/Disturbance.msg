# Same CDR layout as idl/Disturbance.idl (rovsim::msg::Disturbance): the same fields,
# types and order, checked by tests/interop/decode. vehicle_id is the IDL's @key; ROS 2
# topics are unkeyed, which does not change the payload.
#
# rovsim/disturbance — published by rov_disturbance at its rate (eq. 23–26).

# enum DisturbancePreset (idl/): a uint32 on the wire, one of
uint32 PRESET_NONE=0
uint32 PRESET_SMALL=1
uint32 PRESET_MEDIUM=2
uint32 PRESET_LARGE=3
uint32 PRESET_CUSTOM=4
# enum WaveKind (idl/): a uint32 on the wire, one of
uint32 WAVES_NONE=0                      # calm water
uint32 WAVES_REGULAR=1                   # one Airy wave of height H and period T
uint32 WAVES_JONSWAP=2                   # an irregular JONSWAP sea of Hs and Tp

uint32 vehicle_id
uint64 seq
float64 sim_time             # [s] sim time the sample was drawn for
int64 source_time_ns         # [ns] wall clock at publish
float64 valid_until          # [s] sim time of the generator's next sample
float64[3] current_ned       # [m/s] water velocity in NED (horizontal)
float64 current_speed        # [m/s] U_c, eq. 23
float64 current_direction_deg # [deg] γ from north towards east, eq. 23
float64[6] wrench_body       # [N, N·m] external force and moment in body axes
uint32 preset                # enum DisturbancePreset: force preset the model runs (eq. 24–26)
float64 amplitude            # [N] force amplitude A of that preset
# The waves (issue 30). The orbital motion at the vehicle's position at sim_time, and the
# sea that makes it: a reader that builds water/wave_field.h from these fields gets the
# generator's waves, component for component (the plant asks them at every RK4 stage).
float64[3] wave_velocity_ned # [m/s] orbital velocity (the water's is current + this)
float64[3] wave_acceleration_ned # [m/s²] its ∂u/∂t
float64 wave_elevation       # [m] η above the vehicle, up
uint32 wave_kind             # enum WaveKind: WAVES_NONE: calm, every wave field below unused
float64 wave_height          # [m] H (regular) or Hs (JONSWAP)
float64 wave_period          # [s] T (regular) or Tp (JONSWAP)
float64 wave_direction_deg   # [deg] towards which they travel, from north to east
float64 wave_gamma           # [-] JONSWAP peak enhancement γ
float64 wave_spreading_n     # [-] cos^n spreading; 0: long-crested
uint32 wave_components       # JONSWAP: frequencies summed
uint64 wave_seed             # JONSWAP: frequencies, directions and phases
float64 wave_min_frequency_factor # [-] JONSWAP: lowest frequency / ω_p
float64 wave_max_frequency_factor # [-] JONSWAP: highest frequency / ω_p
float64 wave_ramp_s          # [s] the sea grows from calm over this long
float64 wave_start_time      # [s] sim time the sea was set (the ramp's start)
float64 water_depth          # [m] h of the dispersion relation; 0: deep water
float64 gravity              # [m/s²] g of the dispersion relation
float64[<=16] thruster_efficiency # [-] per thruster from sim_time on: 1 healthy, 0 failed; empty: all healthy
