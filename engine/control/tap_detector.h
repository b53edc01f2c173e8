#pragma once
// Release on a tap (002, "Object Retrieving and Passing", last step): "The robot opens its hand
// and releases the object when the time derivative of the shearing force, which represents
// slippage, exceeds the threshold due to the tapping of the cube's bottom by the palm"; the tap
// generates "upward slippage force on the robotic fingers" (002, Scene of Experiment).
//
// 002 measures the shear on its fingertip tactile sensors; here the wrist sensor gives the
// external force on the tool (WristForceEstimator, held payload compensated), and the shear on
// the fingers is its component along the pads, upward. The rule is exactly 002's: fire when
// d(shear)/dt > threshold. A discrete derivative of a raw 1 kHz sensor is mostly noise
// (0.02 N / 1 ms = 20 N/s per sample), so the shear is low-passed first by two cascaded
// first-order stages (critically damped; one stage would still pass the noise's derivative
// almost whole), as 002's Fig. 14 plots a smooth derivative. 002 also shows a first peak when the
// robot picks the object up, so the detector is armed (reset) only for the release and ignores a
// short settling time after that.

#include <Eigen/Core>

namespace handover::control {

struct TapDetectorSettings {
  /// 002 gives no value for the threshold. Ours: a light tap (1–3 N within 30–60 ms) rises at
  /// 50–250 N/s, a person pulling or settling the object changes the force at < 10 N/s (an 8 N/s
  /// pull peaks at ~10 N/s), and noise five times the JR3 model's (0.1 N at 1 kHz) peaks at ~9 N/s
  /// over 10 s after the filter (tests/control/test_force.cpp).
  double derivative_threshold_n_s = 30.0;
  /// Corner of each of the two low-pass stages. Ours: passes a 30 ms tap, removes sample noise.
  double cutoff_hz = 20.0;
  /// After reset, derivatives are not judged for this long (filter start, the end of the
  /// placing motion). Ours.
  double settle_s = 0.1;
  /// 002: "upward slippage force": the shear direction that counts (world up).
  Eigen::Vector3d shear_direction_world{0.0, 0.0, 1.0};
};

class TapDetector {
 public:
  explicit TapDetector(const TapDetectorSettings& settings = {}) : settings_(settings) {}

  /// Arms the detector (the release phase begins); the first update starts the filter.
  void reset() {
    started_ = false;
    fired_ = false;
    derivative_n_s_ = 0.0;
  }
  /// One sample of the external force on the tool (world). True (latched) once a tap is seen.
  bool update(double now_s, const Eigen::Vector3d& f_ext_world);
  /// The same with the shear force already projected (N, positive along the tap direction).
  bool updateShear(double now_s, double shear_n);

  bool fired() const { return fired_; }
  double shear_n() const { return shear_filtered_n_; }
  /// d(shear)/dt of the filtered shear at the latest sample.
  double derivative_n_s() const { return derivative_n_s_; }
  /// Largest derivative seen since reset (after the settling time); for logs and plots.
  double peakDerivative_n_s() const { return peak_n_s_; }

 private:
  TapDetectorSettings settings_;
  bool started_ = false;
  bool fired_ = false;
  double armed_s_ = 0.0;
  double last_s_ = 0.0;
  double shear_stage1_n_ = 0.0;
  double shear_filtered_n_ = 0.0;
  double derivative_n_s_ = 0.0;
  double peak_n_s_ = 0.0;
};

}  // namespace handover::control
