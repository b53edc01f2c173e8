#include "sim/world/sim_skeleton.h"

#include <cmath>
#include <stdexcept>

#include "sim/world/sim_world.h"

namespace handover::sim {
namespace {

// Joint order of the filter's arrays; the hands and wrists are looked up by these.
enum : int {
  kHead,
  kNeck,
  kTorso,
  kHipLeft,
  kHipRight,
  kShoulderLeft,
  kElbowLeft,
  kWristLeft,
  kHandLeft,
  kShoulderRight,
  kElbowRight,
  kWristRight,
  kHandRight,
};

std::array<Eigen::Vector3d, SimSkeletonSource::kJointCount> toArray(const HumanBody::Joints& j) {
  return {j.head,          j.neck,        j.torso,      j.hip_left,  j.hip_right,
          j.left.shoulder, j.left.elbow,  j.left.wrist, j.left.hand, j.right.shoulder,
          j.right.elbow,   j.right.wrist, j.right.hand};
}

void fill(Skeleton& s, const std::array<Eigen::Vector3d, SimSkeletonSource::kJointCount>& p) {
  s.p_world_head = p[kHead];
  s.p_world_neck = p[kNeck];
  s.p_world_torso = p[kTorso];
  s.p_world_hip_left = p[kHipLeft];
  s.p_world_hip_right = p[kHipRight];
  s.left = {p[kShoulderLeft], p[kElbowLeft], p[kWristLeft], p[kHandLeft], 1.0};
  s.right = {p[kShoulderRight], p[kElbowRight], p[kWristRight], p[kHandRight], 1.0};
}

}  // namespace

SimSkeletonSource::SimSkeletonSource(const SimWorld& world, const SimSkeletonParams& params)
    : world_(world), params_(params), rng_(params.seed ^ 0x736b656cULL) {  // "skel"
  if (!(params_.rate_hz > 0.0) || !(params_.lag_time_constant_s >= 0.0) ||
      !(params_.noise_sigma_m >= 0.0)) {
    throw std::invalid_argument("SimSkeletonParams: rate > 0, lag >= 0 and noise >= 0 required");
  }
}

Skeleton SimSkeletonSource::truth() const {
  Skeleton s;
  s.stamp_s = world_.time_s();
  s.tracked = true;
  s.confidence = 1.0;
  fill(s, toArray(world_.human().joints()));
  return s;
}

bool SimSkeletonSource::activeHandHidden() const {
  const HumanBody& human = world_.human();
  const Eigen::Isometry3d T_human_world = human.T_world_human().inverse();
  const HumanBody::Joints j = human.joints();
  const Eigen::Vector3d hand =
      T_human_world * (human.activeArm() == Arm::Left ? j.left.hand : j.right.hand);
  const Eigen::Vector3d torso = T_human_world * j.torso;
  return hand.x() < torso.x() - params_.hand_hidden_behind_m;
}

void SimSkeletonSource::runFrame(long frame, int frames_elapsed) {
  const double period = 1.0 / params_.rate_hz;
  const double elapsed_s = frames_elapsed * period;
  const Joints truth = toArray(world_.human().joints());
  const bool hidden = activeHandHidden();
  hidden_for_s_ = hidden ? hidden_for_s_ + elapsed_s : 0.0;
  visible_for_s_ = hidden ? 0.0 : visible_for_s_ + elapsed_s;
  if (user_tracked_ && hidden_for_s_ >= params_.lose_user_after_s) {
    user_tracked_ = false;
  } else if (!user_tracked_ && visible_for_s_ >= params_.reacquire_after_s) {
    user_tracked_ = true;
    filter_started_ = false;  // a user found anew starts from where it is
  }

  const int hand = world_.human().activeArm() == Arm::Left ? kHandLeft : kHandRight;
  const int wrist = hand - 1;
  if (!filter_started_) {
    filtered_ = truth;
    filter_started_ = true;
  } else {
    // Exact discretisation of the first-order lag over the frames since the last poll (the
    // truth in between is unknown: the later one is used for all of them).
    const double tau = params_.lag_time_constant_s;
    const double a = tau > 0.0 ? 1.0 - std::exp(-elapsed_s / tau) : 1.0;
    for (int i = 0; i < kJointCount; ++i) {
      if (hidden && (i == hand || i == wrist))
        continue;  // an occluded joint keeps its last position
      filtered_[i] += a * (truth[i] - filtered_[i]);
    }
  }

  Joints reported = filtered_;
  for (Eigen::Vector3d& p : reported) {
    for (int k = 0; k < 3; ++k)
      p[k] += params_.noise_sigma_m * noise_(rng_);
  }
  output_ = Skeleton{};
  output_.stamp_s = frame * period;
  output_.tracked = user_tracked_;
  output_.confidence = user_tracked_ ? 1.0 : 0.0;
  fill(output_, reported);
  SkeletonArm& active = world_.human().activeArm() == Arm::Left ? output_.left : output_.right;
  active.hand_confidence = hidden ? 0.0 : 1.0;
}

std::optional<Skeleton> SimSkeletonSource::latest(double now_s) {
  const double period = 1.0 / params_.rate_hz;
  // Frames are due at k·period; only up to the world's time (the truth is not known later).
  const double until_s = std::min(now_s, world_.time_s());
  const auto frame = static_cast<long>(std::floor(until_s / period + 1e-9));
  if (frame > last_frame_) {
    const long elapsed = last_frame_ < 0 ? 1 : frame - last_frame_;
    runFrame(frame, static_cast<int>(std::min<long>(elapsed, 1 << 20)));
    last_frame_ = frame;
  }
  if (last_frame_ < 0 || !output_.tracked)
    return std::nullopt;
  return output_;
}

}  // namespace handover::sim
