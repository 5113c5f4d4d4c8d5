#include "common/frames.h"

#include <algorithm>
#include <cmath>

namespace rovsim {

double wrap_angle(double angle) {
  double wrapped = std::remainder(angle, 2.0 * M_PI);  // in [−π, π]
  if (wrapped <= -M_PI) wrapped += 2.0 * M_PI;
  return wrapped;
}

Matrix3d skew(const Vector3d& a) {
  Matrix3d s;
  s << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return s;
}

Matrix3d rotation_from_euler(const Vector3d& euler) {
  const double cphi = std::cos(euler.x()), sphi = std::sin(euler.x());
  const double cth = std::cos(euler.y()), sth = std::sin(euler.y());
  const double cpsi = std::cos(euler.z()), spsi = std::sin(euler.z());
  Matrix3d r;
  r << cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth,  //
      spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,   //
      -sth, cth * sphi, cth * cphi;
  return r;
}

Matrix3d euler_rate_transform(const Vector3d& euler) {
  const double cphi = std::cos(euler.x()), sphi = std::sin(euler.x());
  const double cth = std::cos(euler.y()), tth = std::tan(euler.y());
  Matrix3d t;
  t << 1.0, sphi * tth, cphi * tth,  //
      0.0, cphi, -sphi,              //
      0.0, sphi / cth, cphi / cth;
  return t;
}

Matrix3d euler_rate_transform_inverse(const Vector3d& euler) {
  const double cphi = std::cos(euler.x()), sphi = std::sin(euler.x());
  const double cth = std::cos(euler.y()), sth = std::sin(euler.y());
  Matrix3d t;
  t << 1.0, 0.0, -sth,        //
      0.0, cphi, cth * sphi,  //
      0.0, -sphi, cth * cphi;
  return t;
}

Matrix3d euler_rate_transform_derivative(const Vector3d& euler, const Vector3d& euler_rate) {
  const double cphi = std::cos(euler.x()), sphi = std::sin(euler.x());
  const double cth = std::cos(euler.y()), sth = std::sin(euler.y()), tth = std::tan(euler.y());
  const double sec2 = 1.0 / (cth * cth);
  Matrix3d d_dphi;
  d_dphi << 0.0, cphi * tth, -sphi * tth,  //
      0.0, -sphi, -cphi,                   //
      0.0, cphi / cth, -sphi / cth;
  Matrix3d d_dtheta;
  d_dtheta << 0.0, sphi * sec2, cphi * sec2,  //
      0.0, 0.0, 0.0,                          //
      0.0, sphi * sth * sec2, cphi * sth * sec2;
  return d_dphi * euler_rate.x() + d_dtheta * euler_rate.y();
}

Matrix6d kinematic_jacobian(const Vector6d& eta) {
  const Vector3d euler = eta.tail<3>();
  Matrix6d j = Matrix6d::Zero();
  j.topLeftCorner<3, 3>() = rotation_from_euler(euler);
  j.bottomRightCorner<3, 3>() = euler_rate_transform(euler);
  return j;
}

Matrix6d kinematic_jacobian_inverse(const Vector6d& eta) {
  const Vector3d euler = eta.tail<3>();
  Matrix6d j = Matrix6d::Zero();
  j.topLeftCorner<3, 3>() = rotation_from_euler(euler).transpose();
  j.bottomRightCorner<3, 3>() = euler_rate_transform_inverse(euler);
  return j;
}

Matrix6d kinematic_jacobian_derivative(const Vector6d& eta, const Vector6d& nu) {
  const Vector3d euler = eta.tail<3>();
  const Matrix3d t = euler_rate_transform(euler);
  const Vector3d euler_rate = t * nu.tail<3>();
  Matrix6d jd = Matrix6d::Zero();
  // Ṙ = R S(ω).
  jd.topLeftCorner<3, 3>() = rotation_from_euler(euler) * skew(nu.tail<3>());
  jd.bottomRightCorner<3, 3>() = euler_rate_transform_derivative(euler, euler_rate);
  return jd;
}

Eigen::Quaterniond quaternion_from_euler(const Vector3d& euler) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(euler.z(), Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(euler.y(), Vector3d::UnitY()) *
                            Eigen::AngleAxisd(euler.x(), Vector3d::UnitX()));
}

Vector3d euler_from_quaternion(const Eigen::Quaterniond& q) {
  const Matrix3d r = q.normalized().toRotationMatrix();
  const double sth = std::clamp(-r(2, 0), -1.0, 1.0);
  return Vector3d(std::atan2(r(2, 1), r(2, 2)), std::asin(sth), std::atan2(r(1, 0), r(0, 0)));
}

}  // namespace rovsim
