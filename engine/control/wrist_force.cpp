#include "engine/control/wrist_force.h"

#include <Eigen/LU>
#include <cmath>
#include <numbers>

namespace handover::control {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return s;
}

Wrench rotateToWorld(const Wrench& w_sensor, const Eigen::Matrix3d& R_world_sensor) {
  Wrench w;
  w.head<3>() = R_world_sensor * w_sensor.head<3>();
  w.tail<3>() = R_world_sensor * w_sensor.tail<3>();
  return w;
}

}  // namespace

Wrench gravityWrenchSensor(const ToolMass& mass, const Eigen::Matrix3d& R_world_sensor,
                           const Eigen::Vector3d& gravity_world) {
  Wrench w;
  w.head<3>() = R_world_sensor.transpose() * (mass.mass_kg * gravity_world);
  w.tail<3>() = mass.com_sensor.cross(w.head<3>());
  return w;
}

WristForceEstimator::WristForceEstimator(const ToolMass& tool, const WristForceSettings& settings)
    : tool_(tool), settings_(settings) {}

Wrench WristForceEstimator::gravitySensor(const Eigen::Matrix3d& R_world_sensor) const {
  return gravityWrenchSensor(tool_, R_world_sensor, settings_.gravity_world) +
         gravityWrenchSensor(payload_, R_world_sensor, settings_.gravity_world);
}

void WristForceEstimator::tare(const Wrench& w_sensor, const Eigen::Matrix3d& R_world_sensor) {
  setBias(w_sensor - gravitySensor(R_world_sensor));
}

void WristForceEstimator::setBias(const Wrench& bias_sensor) {
  bias_sensor_ = bias_sensor;
  tared_ = true;
  filter_started_ = false;
}

void WristForceEstimator::setPayload(double mass_kg, const Eigen::Vector3d& com_sensor) {
  payload_.mass_kg = mass_kg;
  payload_.com_sensor = com_sensor;
}

const Wrench& WristForceEstimator::update(const Wrench& w_sensor,
                                          const Eigen::Matrix3d& R_world_sensor, double dt_s) {
  raw_world_ =
      rotateToWorld(w_sensor - bias_sensor_ - gravitySensor(R_world_sensor), R_world_sensor);
  if (!raw_world_.allFinite()) {
    return filtered_world_;  // a corrupt sample must not poison the filter state
  }
  if (!filter_started_) {
    filtered_world_ = raw_world_;
    filter_started_ = true;
  } else if (dt_s > 0.0) {
    // Exact discretisation of the first-order lag τ·ẏ + y = x for a sample held over dt.
    const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * settings_.cutoff_hz * dt_s);
    filtered_world_ += alpha * (raw_world_ - filtered_world_);
  }
  return filtered_world_;
}

void ToolCalibration::clear() {
  *this = ToolCalibration(gravity_world_);
}

void ToolCalibration::addSample(const Wrench& w_sensor, const Eigen::Matrix3d& R_world_sensor) {
  const Eigen::Vector3d u = R_world_sensor.transpose() * gravity_world_;  // per kg
  const Eigen::Vector3d F = w_sensor.head<3>();
  const Eigen::Vector3d M = w_sensor.tail<3>();
  Eigen::Matrix<double, 3, 4> A;
  A.col(0) = u;
  A.rightCols<3>().setIdentity();
  AtA_force_ += A.transpose() * A;
  Atb_force_ += A.transpose() * F;
  const Eigen::Matrix3d ux = skew(u);
  S_uxT_ux_ += ux.transpose() * ux;
  S_ux_ += ux;
  S_uxT_M_ += ux.transpose() * M;
  S_M_ += M;
  ++samples_;
}

bool ToolCalibration::solve(ToolMass& tool, Wrench& bias_sensor) const {
  if (samples_ < 3) {
    return false;
  }
  Eigen::FullPivLU<Eigen::Matrix4d> lu_force(AtA_force_);
  lu_force.setThreshold(1e-6);
  if (lu_force.rank() < 4) {
    return false;
  }
  const Eigen::Vector4d xf = lu_force.solve(Atb_force_);
  const double m = xf(0);
  if (!(m > 0.0)) {
    return false;
  }
  // Rows per sample: [−m[u]×, I]·[c; b_M] = M.
  Eigen::Matrix<double, 6, 6> AtA;
  AtA.topLeftCorner<3, 3>() = m * m * S_uxT_ux_;
  AtA.topRightCorner<3, 3>() = -m * S_ux_.transpose();
  AtA.bottomLeftCorner<3, 3>() = -m * S_ux_;
  AtA.bottomRightCorner<3, 3>() = static_cast<double>(samples_) * Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 6, 1> Atb;
  Atb.head<3>() = -m * S_uxT_M_;
  Atb.tail<3>() = S_M_;
  Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu_moment(AtA);
  lu_moment.setThreshold(1e-6);
  if (lu_moment.rank() < 6) {
    return false;
  }
  const Eigen::Matrix<double, 6, 1> xm = lu_moment.solve(Atb);
  tool.mass_kg = m;
  tool.com_sensor = xm.head<3>();
  bias_sensor.head<3>() = xf.tail<3>();
  bias_sensor.tail<3>() = xm.tail<3>();
  return true;
}

}  // namespace handover::control
