#include "gui/session/engine_session.h"

#include <QTimer>
#include <cmath>
#include <stdexcept>

#include "engine/vision/vision_status.h"

namespace handover::console {
namespace {

/// Longest stretch of cycles before the worker returns to its event loop (requests, start).
constexpr double kSliceBudgetS = 0.015;
/// The GUI samples at ≤ 30 Hz: publishing parameters and images faster is wasted work.
constexpr double kPublishPeriodS = 1.0 / 30.0;

Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R) {
  // R = Rz(yaw) Ry(pitch) Rx(roll), the usual robot convention.
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
          std::atan2(R(1, 0), R(0, 0))};
}

std::optional<Eigen::Vector2d> projectWorld(const RgbdFrame& frame,
                                            const Eigen::Vector3d& p_world) {
  if (frame.intrinsics.width <= 0)
    return std::nullopt;
  const Eigen::Vector3d p_camera = frame.T_world_camera.inverse() * p_world;
  if (p_camera.z() <= 0.05)
    return std::nullopt;
  return frame.intrinsics.project(p_camera);
}

}  // namespace

EngineSession::EngineSession(SessionStore& store, QObject* parent)
    : EngineSession(store, &makeEpisodeSource, parent) {}

EngineSession::EngineSession(SessionStore& store, SourceFactory factory, QObject* parent)
    : QObject(parent), store_(store), factory_(std::move(factory)), timer_(new QTimer(this)) {
  timer_->setSingleShot(true);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &EngineSession::slice);
  wall_.start();
}

EngineSession::~EngineSession() {
  shutdown();
}

void EngineSession::start(const SessionConfig& config) {
  if (source_) {
    emit startFailed(tr("A task is already running: abort it first."));
    return;
  }
  try {
    std::unique_ptr<runner::EpisodeSource> source = factory_(config);
    if (!source)
      throw std::runtime_error("connection: no episode source for it");
    source->start();
    source_ = std::move(source);
  } catch (const std::exception& e) {
    emit startFailed(QString::fromStdString(e.what()));
    return;
  }
  config_ = config;
  pause_requested_ = false;
  abort_requested_ = false;
  estop_requested_ = false;
  paused_ = false;
  abort_sent_ = false;
  running_ = true;
  last_frame_stamp_s_ = -1.0;
  last_overview_sim_s_ = -1e9;
  last_parameters_wall_s_ = last_frames_wall_s_ = -1.0;
  p_world_tcp_last_ = source_->engine().arm().T_world_tcp.translation();
  last_cycle_s_ = source_->now_s();
  pace_wall_s_ = wall_.nsecsElapsed() * 1e-9;
  pace_sim_s_ = source_->now_s();
  store_.beginEpisode(task::taskKindName(source_->task().kind));
  store_.setState(SessionState::Running);
  for (const task::EngineEvent& e : source_->drainEvents())
    store_.pushEvent(e);
  publishParameters();
  publishOverview();
  emit episodeStarted();
  scheduleNext(0.0);
}

void EngineSession::shutdown() {
  if (!source_)
    return;
  timer_->stop();
  source_->emergencyStop();
  finishEpisode();
}

void EngineSession::scheduleNext(double wait_ms) {
  timer_->start(std::max(0, static_cast<int>(std::floor(wait_ms))));
}

void EngineSession::slice() {
  if (!source_)
    return;
  if (estop_requested_.exchange(false)) {
    source_->emergencyStop();
    cycleDone();
    finishEpisode();
    return;
  }
  if (abort_requested_.exchange(false) && !abort_sent_) {
    source_->cancel();
    abort_sent_ = true;
    pause_requested_ = false;  // a cancel must run its safe end
  }
  const bool pause = pause_requested_.load();
  if (pause != paused_) {
    paused_ = pause;
    store_.setState(paused_ ? SessionState::Paused : SessionState::Running);
    // Resume paces from now: the simulation does not race to catch up the paused time.
    pace_wall_s_ = wall_.nsecsElapsed() * 1e-9;
    pace_sim_s_ = source_->now_s();
  }
  if (paused_) {
    // The lock-step simulation is frozen with the robot in it; look for requests now and then.
    scheduleNext(20.0);
    return;
  }
  const double slice_start = wall_.nsecsElapsed() * 1e-9;
  const double period = source_->engine().settings().control_period_s;
  bool more = true;
  while (more) {
    const double wall_s = wall_.nsecsElapsed() * 1e-9;
    if (config_.speed > 0.0) {
      const double sim_due = pace_sim_s_ + (wall_s - pace_wall_s_) * config_.speed;
      if (source_->now_s() + period > sim_due) {
        scheduleNext((source_->now_s() + period - sim_due) / config_.speed * 1e3);
        return;
      }
      // Far behind (a slow vision frame, a busy machine): drop the backlog rather than race.
      if (sim_due - source_->now_s() > 0.25) {
        pace_wall_s_ = wall_s;
        pace_sim_s_ = source_->now_s();
      }
    }
    if (wall_s - slice_start > kSliceBudgetS)
      break;
    more = source_->step();
    cycleDone();
    if (estop_requested_.load())
      break;
  }
  if (!more) {
    finishEpisode();
    return;
  }
  scheduleNext(0.0);
}

void EngineSession::cycleDone() {
  const task::Engine& engine = source_->engine();
  const task::EngineTelemetry& t = engine.telemetry();
  const double dt = std::max(1e-6, t.stamp_s - last_cycle_s_);
  last_cycle_s_ = t.stamp_s;
  PlotSample s;
  s.t_s = t.stamp_s;
  s.zone = static_cast<std::int8_t>(t.zone);
  if (t.zone >= 0) {
    s.err_x_m = static_cast<float>(t.visual_error_m.x());
    s.err_y_m = static_cast<float>(t.visual_error_m.y());
  } else {
    s.err_x_m = s.err_y_m = std::numeric_limits<float>::quiet_NaN();
  }
  s.tcp_speed_mps = static_cast<float>((t.p_world_tcp - p_world_tcp_last_).norm() / dt);
  p_world_tcp_last_ = t.p_world_tcp;
  for (int i = 0; i < 6; ++i)
    s.wrench[i] = static_cast<float>(t.f_ext_world[i]);
  s.force_limit_n = static_cast<float>(engine.verdict().force_limit_n);
  store_.pushSample(s);
  for (const task::EngineEvent& e : source_->drainEvents())
    store_.pushEvent(e);

  const double wall_s = wall_.nsecsElapsed() * 1e-9;
  if (wall_s - last_parameters_wall_s_ >= kPublishPeriodS) {
    last_parameters_wall_s_ = wall_s;
    publishParameters();
  }
  if (engine.lastFrame().stamp_s != last_frame_stamp_s_ &&
      wall_s - last_frames_wall_s_ >= kPublishPeriodS) {
    last_frames_wall_s_ = wall_s;
    last_frame_stamp_s_ = engine.lastFrame().stamp_s;
    publishFrames();
  }
  if (config_.overview_hz > 0.0 &&
      source_->now_s() - last_overview_sim_s_ >= 1.0 / config_.overview_hz)
    publishOverview();
}

void EngineSession::publishParameters() {
  const task::Engine& engine = source_->engine();
  const task::EngineTelemetry& t = engine.telemetry();
  const task::TargetView& target = engine.target();
  const safety::SafetyVerdict& v = engine.verdict();
  const RgbdFrame& frame = engine.lastFrame();
  ParameterSnapshot& p = parameters_;
  p = {};
  p.stamp_s = t.stamp_s;
  p.phase = engine.phaseName();
  const task::TaskSpec& spec = source_->task();
  p.task = std::string(task::taskKindName(spec.kind)) + " · " + spec.object.name +
           (spec.kind == task::TaskKind::FromHuman ? " → " + spec.place.name : std::string());
  p.target_seen = t.target_seen;
  if (const perception::Percept* percept = engine.lastPercept()) {
    p.vision_status = std::string(vision::statusName(percept->packet.status));
    p.time_dif_s = percept->packet.time_dif_s;
    if (vision::hasTarget(percept->packet.status)) {
      p.p_camera_target_m = percept->packet.p_camera_target;
      if (percept->packet.p_camera_target.z() > 0.05 && frame.intrinsics.width > 0)
        p.target_px = frame.intrinsics.project(percept->packet.p_camera_target);
    }
  } else {
    p.vision_status = std::string(vision::statusName(t.vision_status));
  }
  if (target.tracked)
    p.p_world_target_m = target.p_world;
  if (target.p_world_skeleton_hand) {
    p.p_world_hand_m = *target.p_world_skeleton_hand;
    p.hand_px = projectWorld(frame, *target.p_world_skeleton_hand);
  }
  p.graspable = target.graspable;
  p.object_width_m = target.object_width_m;
  p.zone = t.zone;
  p.visual_error_m = t.visual_error_m;
  p.sf_body = v.trip == safety::Trip::Body;
  p.sf_hand = v.trip == safety::Trip::Hand || target.fingers_in_grasp_area;
  p.sf_force = v.trip == safety::Trip::Force;
  p.trip = std::string(safety::tripName(v.trip));
  p.verdict_reason = v.reason;
  p.body_distance_m = std::isfinite(v.body_distance_m) ? v.body_distance_m : 0.0;
  p.force_n = v.force_n;
  p.force_limit_n = v.force_limit_n;
  p.speed_scale = v.speed_scale;
  p.forbid_close = v.forbid_close;
  p.p_world_tcp_m = engine.arm().T_world_tcp.translation();
  p.rpy_world_tcp_rad = rollPitchYaw(engine.arm().T_world_tcp.linear());
  p.gripper_width_m = t.gripper_width_m;
  p.gripper_force_n = t.gripper_force_n;
  store_.setParameters(p);
}

void EngineSession::publishFrames() {
  const task::Engine& engine = source_->engine();
  const RgbdFrame& frame = engine.lastFrame();
  if (frame.bgr.empty())
    return;
  store_.setPane(Pane::EyeRgb, bgrToRgbImage(frame.bgr, rgb_pool_), frame.stamp_s);
  if (!frame.depth_m.empty())
    store_.setPane(Pane::EyeDepth, depthToColourImage(frame.depth_m, 0.4, 2.5, depth_pool_),
                   frame.stamp_s);
  ProcessedOverlay overlay;
  overlay.percept = engine.lastPercept();
  const runner::VisionDetections detections = source_->visionDetections();
  overlay.wrist = detections.wrist;
  overlay.surface = detections.surface;
  if (const auto& hand = engine.target().p_world_skeleton_hand)
    overlay.p_camera_hand = frame.T_world_camera.inverse() * *hand;
  overlay.zone0_radius_m = engine.settings().zones.zones[0].max_error_m;
  overlay.object_label = QStringLiteral("%1 %2")
                             .arg(source_->task().object.id)
                             .arg(QString::fromStdString(source_->task().object.name));
  store_.setPane(Pane::Processed, drawProcessedView(frame, overlay, processed_ws_, processed_pool_),
                 frame.stamp_s);
}

void EngineSession::publishOverview() {
  last_overview_sim_s_ = source_->now_s();
  if (!source_->renderOverview(overview_frame_)) {
    config_.overview_hz = 0.0;  // no overview camera here: the pane keeps its placeholder
    return;
  }
  store_.setPane(Pane::Overview, bgrToRgbImage(overview_frame_.bgr, overview_pool_),
                 overview_frame_.stamp_s);
}

void EngineSession::finishEpisode() {
  if (!source_)
    return;
  publishParameters();
  const runner::EpisodeEnd end = source_->finish();
  SessionOutcome o;
  o.success = end.engine.success;
  o.failure = end.engine.failure;
  o.detail = end.engine.detail;
  o.duration_s = end.engine.duration_s;
  o.ended_s = end.engine.started_s + end.engine.duration_s;
  o.final_error_m = end.final_error_m;
  o.phase_durations_s = end.engine.phase_durations_s;
  if (end.state_at_end && end.state_settled)
    o.tcp_drift_after_end_m =
        (end.state_settled->T_world_tcp.translation() - end.state_at_end->T_world_tcp.translation())
            .norm();
  for (const task::EngineEvent& e : source_->drainEvents())
    store_.pushEvent(e);
  store_.setOutcome(o);
  store_.setState(SessionState::Finished);
  source_.reset();
  running_ = false;
  timer_->stop();
  emit episodeFinished(o.success, QString::fromStdString(o.failure));
}

}  // namespace handover::console
