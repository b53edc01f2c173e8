#pragma once
// What the engine's worker thread hands the console: plain values, copied under the store's
// lock (session_store.h). No widgets here; QImage is the panes' currency and is implicitly
// shared, so handing one over costs a reference count, not a copy.

#include <Eigen/Core>
#include <QImage>
#include <QString>
#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/task/engine_events.h"

namespace handover::console {

/// One control cycle for the plots (000 Fig. 9: visual error over the zones, robot motion;
/// 002/003: tool forces). float: a plot needs no more, and 60 s at 1 kHz stays small.
struct PlotSample {
  double t_s = 0.0;
  float err_x_m = 0.0f, err_y_m = 0.0f;  ///< Visual error, camera x–y (000 Eq. 6).
  std::int8_t zone = -1;                 ///< Its zone; −1 without a target.
  float tcp_speed_mps = 0.0f;            ///< The robot's motion (|tcp velocity| by the model).
  std::array<float, 6> wrench{};  ///< Tared tool wrench, world: Fx Fy Fz (N), Tx Ty Tz (N m).
  float force_limit_n = 0.0f;     ///< SF_force's limit for this cycle's motion.
};

/// The parameter panel's values at the newest cycle, SI units (the panel shows mm).
struct ParameterSnapshot {
  double stamp_s = 0.0;
  std::string phase;
  std::string task;  ///< "to-human object juice-box" …
  std::string vision_status;
  double time_dif_s = 0.0;  ///< 000 Eq. 1's time_dif of the newest percept.
  bool target_seen = false;
  std::optional<Eigen::Vector2d> target_px;          ///< The tracking point in the image.
  std::optional<Eigen::Vector3d> p_camera_target_m;  ///< …in the camera frame (Eq. 1 packet).
  std::optional<Eigen::Vector3d> p_world_target_m;   ///< The engine's target (where a grip goes).
  std::optional<Eigen::Vector2d> hand_px;            ///< The body tracker's hand, projected.
  std::optional<Eigen::Vector3d> p_world_hand_m;     ///< …in the world.
  std::optional<bool> graspable;                     ///< 000 Eq. 4.
  std::optional<double> object_width_m;
  int zone = -1;
  Eigen::Vector2d visual_error_m = Eigen::Vector2d::Zero();
  // The safety features of 000 §3D: 1 = tripped.
  bool sf_body = false, sf_hand = false, sf_force = false;
  std::string trip;  ///< Any trip's name ("safety_body", "vision_lost", …), "" for none.
  std::string verdict_reason;
  double body_distance_m = 0.0;  ///< 0 when no body point is seen.
  double force_n = 0.0, force_limit_n = 0.0;
  double speed_scale = 0.0;
  bool forbid_close = true;
  Eigen::Vector3d p_world_tcp_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_world_tcp_rad = Eigen::Vector3d::Zero();  ///< Roll, pitch, yaw (XYZ).
  double gripper_width_m = 0.0, gripper_force_n = 0.0;
};

/// The camera panes (001 Fig. 7/10: raw above, processed below; and the fixed overview).
enum class Pane { EyeRgb, EyeDepth, Processed, Overview };
inline constexpr int kPaneCount = 4;

struct PaneImage {
  QImage image;          ///< Format_RGB888 (never touched again by the worker once handed over).
  double stamp_s = 0.0;  ///< Exposure time on the engine's clock.
  std::uint64_t serial = 0;  ///< Frames produced so far for this pane (0 = none yet).
};

/// An engine event as it reached the console, with when it was posted on the steady clock
/// (the benchmark measures event → visible from it).
struct ConsoleEvent {
  task::EngineEvent event;
  qint64 posted_ns = 0;  ///< steadyNowNs() when the worker stored it.
};

/// The steady clock in ns, one reference for every thread (event latency).
inline qint64 steadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

enum class SessionState { Idle, Running, Paused, Finished };

/// How the last episode ended (shown in the window, kept until the next start).
struct SessionOutcome {
  bool success = false;
  std::string failure, detail;
  double duration_s = 0.0;
  double ended_s = 0.0;  ///< On the engine's clock.
  std::optional<double> final_error_m;
  std::vector<std::pair<std::string, double>> phase_durations_s;
  /// How far the robot's tcp moved (by its controller) between the episode's end and the
  /// world having settled 1.2 s later: a stopped robot stays put.
  double tcp_drift_after_end_m = 0.0;
};

}  // namespace handover::console
