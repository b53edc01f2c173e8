#pragma once
// The external wrench on the tool, in world, from the raw wrist sensor (RobotState::wrench_sensor).
//
// Sensor convention (sim/physics/sim_arm.h, and a real JR3 mounted the same way): the wrench
// exerted BY the tool side ON the sensor, in the sensor frame (flange axes), moment about the
// sensor origin, not tared. At rest it reads the tool's weight: with tool mass m and centre of
// mass c (sensor frame), F = R_world_sensorᵀ·m·g_world and M = c × F, plus the sensor's bias b.
// A force f applied to the tool by the world adds R_world_sensorᵀ·f. So
//   w_ext_world = blockdiag(R, R) · (w_sensor − b − w_gravity(R))
// with w_gravity covering the tool and any known payload. The result is low-pass filtered
// (first order) because the moving hand's inertia and the sensor noise make the raw reading
// jittery (003 §IV-C: "the mass of the hand creates a non-zero measurement when the arm moves").

#include <Eigen/Core>

#include "engine/robot/spatial.h"

namespace handover::control {

/// Mass properties of what hangs on the sensor.
struct ToolMass {
  double mass_kg = 0.0;
  Eigen::Vector3d com_sensor = Eigen::Vector3d::Zero();  ///< Centre of mass, sensor frame, m.
};

struct WristForceSettings {
  /// Cut-off of the first-order low-pass on the external wrench. Ours: above the 30 Hz control
  /// and camera rate of 004 §VII, so contact events are not delayed by more than ~5 ms.
  double cutoff_hz = 30.0;
  Eigen::Vector3d gravity_world{0.0, 0.0, -9.81};
};

/// The gravity wrench of a mass on the sensor (sensor frame, moment about its origin).
Wrench gravityWrenchSensor(const ToolMass& mass, const Eigen::Matrix3d& R_world_sensor,
                           const Eigen::Vector3d& gravity_world);

class WristForceEstimator {
 public:
  explicit WristForceEstimator(const ToolMass& tool, const WristForceSettings& settings = {});

  /// Estimates the sensor bias from a reading taken at rest with nothing touching the tool
  /// (payload included if one is set). Restarts the filter.
  void tare(const Wrench& w_sensor, const Eigen::Matrix3d& R_world_sensor);
  /// Sets the bias directly (e.g. from ToolCalibration). Restarts the filter.
  void setBias(const Wrench& bias_sensor);
  /// A held object whose weight should no longer count as external (mass, COM in sensor frame).
  void setPayload(double mass_kg, const Eigen::Vector3d& com_sensor);
  void clearPayload() { payload_ = ToolMass{}; }
  /// Restarts the low-pass: the next update starts from its own value.
  void resetFilter() { filter_started_ = false; }

  /// One sensor sample → the filtered external wrench on the tool in world (force first,
  /// moment about the sensor origin in world axes). dt_s ≤ 0 holds the filter.
  const Wrench& update(const Wrench& w_sensor, const Eigen::Matrix3d& R_world_sensor, double dt_s);

  const Wrench& externalWorld() const { return filtered_world_; }
  /// The same sample before the low-pass.
  const Wrench& externalWorldRaw() const { return raw_world_; }
  const Wrench& bias() const { return bias_sensor_; }
  bool tared() const { return tared_; }
  const ToolMass& tool() const { return tool_; }
  const ToolMass& payload() const { return payload_; }
  /// Tool plus payload gravity wrench for this orientation (sensor frame).
  Wrench gravitySensor(const Eigen::Matrix3d& R_world_sensor) const;

 private:
  ToolMass tool_;
  ToolMass payload_;
  WristForceSettings settings_;
  Wrench bias_sensor_ = Wrench::Zero();
  Wrench raw_world_ = Wrench::Zero();
  Wrench filtered_world_ = Wrench::Zero();
  bool tared_ = false;
  bool filter_started_ = false;
};

/// Finds the tool's mass, centre of mass and the sensor bias from readings at rest in several
/// orientations (least squares; at least three whose sensor-frame gravity directions do not lie
/// on one line: two leave the COM free along their difference; more is better). F = m·(Rᵀg) + b_F
/// is linear in (m, b_F); with m known, M = −[m·Rᵀg]× c + b_M is linear in (c, b_M). Fixed-size
/// normal equations: no allocation.
class ToolCalibration {
 public:
  explicit ToolCalibration(const Eigen::Vector3d& gravity_world = {0.0, 0.0, -9.81})
      : gravity_world_(gravity_world) {}

  void addSample(const Wrench& w_sensor, const Eigen::Matrix3d& R_world_sensor);
  void clear();
  int samples() const { return samples_; }
  /// False when the orientations do not determine the solution (too few or too
  /// similar orientations); tool and bias are then left untouched.
  bool solve(ToolMass& tool, Wrench& bias_sensor) const;

 private:
  Eigen::Vector3d gravity_world_;
  int samples_ = 0;
  // Force problem: unknowns [m, bFx, bFy, bFz].
  Eigen::Matrix4d AtA_force_ = Eigen::Matrix4d::Zero();
  Eigen::Vector4d Atb_force_ = Eigen::Vector4d::Zero();
  // Moment problem needs m first, so keep the sums that let it be built afterwards:
  // for each sample u = Rᵀg (unit mass), M: Σ [u]×ᵀ[u]×, Σ [u]×, Σ [u]×ᵀ M, Σ M.
  Eigen::Matrix3d S_uxT_ux_ = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d S_ux_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d S_uxT_M_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d S_M_ = Eigen::Vector3d::Zero();
};

}  // namespace handover::control
