// Desired pose η_d(t) with its analytic first and second derivatives, in NED.
#pragma once

#include "common/types.h"

namespace rovsim {

struct ReferencePoint {
  Vector6d eta = Vector6d::Zero();       // [m, rad] η_d
  Vector6d eta_dot = Vector6d::Zero();   // η̇_d
  Vector6d eta_ddot = Vector6d::Zero();  // η̈_d
};

class TrajectoryReference {
 public:
  virtual ~TrajectoryReference() = default;
  virtual ReferencePoint at(double t) const = 0;  // t [s] sim time
};

// Holds one pose: η̇_d = η̈_d = 0.
class HoldReference : public TrajectoryReference {
 public:
  explicit HoldReference(const Vector6d& pose) : pose_(pose) {}
  ReferencePoint at(double) const override {
    ReferencePoint p;
    p.eta = pose_;
    return p;
  }

 private:
  Vector6d pose_;
};

}  // namespace rovsim
