// What one thruster delivers for the thrust it is commanded: a dead band, forward and reverse
// steady-state curves, and a first-order lag whose rate is slew-limited
// (docs/thruster-dynamics.md). No DDS; the plant (plant/plant_simulator.h) runs one per thruster.
//
// For a command c [N] (already within the thruster's limits [−max_reverse_n, max_forward_n]):
//   target   r = 0                 if |c| <= d            (dead band d [N])
//              = F(c)              if c > d               (forward curve, thrust_curve.h)
//              = −R(−c)            if c < −d              (reverse curve, on magnitudes)
//   output   ḟ = sat_s((r − f) / τ)                       (lag τ [s], slew limit s [N/s])
// where sat_s clamps to [−s, s]. τ = 0 with s = ∞ is ideal: f = r at once. τ = 0 with s finite
// ramps at ±s onto r. s = ∞ with τ > 0 is the plain lag of UUV Simulator's first-order thruster
// model. With r held over a step this ODE is solved exactly (no integration error, stable for
// any step): with e = r − f(0) and band b = s τ,
//   |e| <= b:  f(t) = r − e e^(−t/τ)
//   |e| >  b:  f(t) = f(0) + sign(e) s t                   for t <= t₁ = (|e| − b) / s,
//              f(t) = r − sign(e) b e^(−(t − t₁)/τ)        after.
// The output moves monotonically from f(0) towards r, so it never overshoots r nor leaves the
// thruster's limits. A unit step with s = ∞ reaches 1 − e⁻¹ = 63.2 % at t = τ.
#pragma once

#include "common/config.h"
#include "vehicle/thrust_curve.h"

namespace rovsim {

struct ThrusterDynamicsParams {
  double time_constant_s = 0.0;  // τ [s] in [0, 10]; 0 = no lag
  double slew_rate_n_s = 0.0;    // s [N/s] in [0, 1e7], the largest |ḟ|; 0 = no limit
  double dead_band_n = 0.0;      // d [N] >= 0, below the thruster's limits; 0 = none
  ThrustCurve forward;           // F, for commands > 0; empty = identity
  ThrustCurve reverse;           // R, on magnitudes, for commands < 0; empty = identity

  // Every term off: the thruster delivers its command at once, exactly.
  bool ideal() const {
    return time_constant_s == 0.0 && slew_rate_n_s == 0.0 && dead_band_n == 0.0 &&
           forward.identity() && reverse.identity();
  }

  // Reads the keys time_constant_s, slew_rate_n_s, dead_band_n, forward and reverse of `block`;
  // an absent key keeps `defaults`' value (a curve is replaced whole). Refused with the file, key
  // and value: anything outside the ranges above, a dead band not below both limits, a curve
  // that thrust_curve.h refuses or whose thrust exceeds max_forward_n / max_reverse_n.
  static ThrusterDynamicsParams from_config(const ConfigNode& block,
                                            const ThrusterDynamicsParams& defaults,
                                            double max_forward_n, double max_reverse_n);
};

class ThrusterDynamics {
 public:
  // Throws std::invalid_argument, with the value, if a parameter is outside its range.
  explicit ThrusterDynamics(const ThrusterDynamicsParams& params = {});

  const ThrusterDynamicsParams& params() const { return params_; }

  // [N] the steady thrust for command c [N]: dead band, then the curve of c's direction.
  double target(double command_n) const;
  // [N] a command whose steady thrust is thrust_n (target()'s inverse, for a thruster manager
  // that knows its thrusters' curves): 0 for 0; otherwise the curve of thrust_n's direction read
  // backwards, and at least just past the dead band (a thrust the dead band's edge cannot give
  // less of gets that edge's, the nearest it can). target(command_for(f)) = f wherever the
  // curves reach f beyond the dead band.
  double command_for(double thrust_n) const;

  // [N] the output t >= 0 [s] after the present one with command c held (the exact solution
  // above). For an ideal thruster the command's target at any t, 0 included. Const, allocates
  // nothing.
  double output_at(double command_n, double t) const;

  // Moves the output on by dt [s] with command c held: output() becomes output_at(c, dt).
  void advance(double command_n, double dt) { output_ = output_at(command_n, dt); }

  double output() const { return output_; }  // [N] f, what the thruster delivers now
  void reset(double output_n) { output_ = output_n; }

 private:
  ThrusterDynamicsParams params_;
  double slew_ = 0.0;    // [N/s] s, +∞ for no limit
  double output_ = 0.0;  // [N] f
};

}  // namespace rovsim
