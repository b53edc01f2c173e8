#include "engine/vision/herb/held_object_box.h"

#include <algorithm>
#include <cmath>

#include "engine/vision/frame_check.h"

namespace handover::vision::herb {
namespace {

double quantile(std::vector<double>& v, double q) {
  const auto k = static_cast<long>(std::lround(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

}  // namespace

HeldObjectBox HeldObjectBoxExtractor::extract(
    const RgbdFrame& frame, const Eigen::Isometry3d& T_world_hand,
    const std::optional<Eigen::Vector3d>& p_world_wrist,
    const std::optional<Eigen::Vector3d>& p_world_robot_hand) {
  HeldObjectBox r;
  r.stamp_s = frame.stamp_s;
  r.packet.status = VisionStatus::InvalidInput;
  r.packet.time_dif_s = clock_.tick(frame.stamp_s);
  if (std::string why = prepareFrame(frame, FrameNeeds::RgbAndDepth, depth_); !why.empty()) {
    r.reason = std::move(why);
    return r;
  }
  if (!T_world_hand.matrix().allFinite() || !frame.T_world_camera.matrix().allFinite()) {
    r.reason = "hand frame or camera pose is not finite";
    return r;
  }
  r.packet.status = VisionStatus::Lost;

  // Steps 1–2: the cloud in the hand frame, cropped.
  CropBox box;
  box.T_world_box = T_world_hand;
  box.min_box = params_.crop_min_h;
  box.max_box = params_.crop_max_h;
  const int step = std::max(1, params_.step_px);
  const cv::Rect roi =
      cropToBox(depth_, frame.intrinsics, frame.T_world_camera, box, step, points_);
  const int n = static_cast<int>(points_.size());
  if (n == 0) {
    r.reason = "no depth points in the box around the hand";
    return r;
  }

  // Step 3: contiguous points. Grid cells of the decimated image link to their neighbours up
  // to two cells away (bridging single-pixel holes) when their depths agree.
  grid_.create((depth_.rows + step - 1) / step, (depth_.cols + step - 1) / step);
  const cv::Rect groi(roi.x / step, roi.y / step, (roi.width + step - 1) / step + 1,
                      (roi.height + step - 1) / step + 1);
  const cv::Rect cells = groi & cv::Rect(0, 0, grid_.cols, grid_.rows);
  grid_(cells).setTo(-1);
  sets_.reset(n);
  for (int i = 0; i < n; ++i)
    grid_(points_[i].v / step, points_[i].u / step) = i;
  auto depthOf = [&](int i) { return depth_(points_[i].v, points_[i].u); };
  constexpr int kOffsets[][2] = {{0, 1}, {1, -1}, {1, 0}, {1, 1}, {0, 2}, {2, 0}, {2, -2}, {2, 2}};
  for (int i = 0; i < n; ++i) {
    const int gr = points_[i].v / step;
    const int gc = points_[i].u / step;
    const double z = depthOf(i);
    const double tol = params_.link_m + params_.link_sigmas * 1.425e-3 * z * z;
    for (const auto& o : kOffsets) {
      const int rr = gr + o[0], cc = gc + o[1];
      if (!cells.contains(cv::Point(cc, rr)))
        continue;
      const int j = grid_(rr, cc);
      if (j < 0 || std::abs(depthOf(j) - z) > tol)
        continue;
      sets_.unite(i, j);
    }
  }
  cluster_size_.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i)
    ++cluster_size_[sets_.find(i)];

  // Step 4: the cluster nearest the hand origin, among those that are not stray outliers.
  int hand_root = -1;
  double best = 1e9;
  for (int i = 0; i < n; ++i) {
    if (cluster_size_[i] >= params_.min_cluster_points)
      ++r.clusters;
    const int root = sets_.find(i);
    if (cluster_size_[root] < params_.min_cluster_points)
      continue;
    const double d = points_[i].p_box.norm();
    if (d < best) {
      best = d;
      hand_root = root;
    }
  }
  if (hand_root < 0) {
    r.reason = "no cluster of points near the hand";
    return r;
  }
  r.hand_cluster_points = cluster_size_[hand_root];

  // Step 5: is the robot's hand part of the hand cluster?
  if (p_world_robot_hand) {
    const Eigen::Vector3d robot_h = T_world_hand.inverse() * *p_world_robot_hand;
    int around = 0;
    for (int i = 0; i < n; ++i) {
      if (sets_.find(i) == hand_root &&
          (points_[i].p_box - robot_h).norm() <= params_.robot_radius_m)
        ++around;
    }
    if (around >= params_.robot_min_points) {
      r.robot_in_hand_cluster = true;
      r.packet.status = VisionStatus::HandOnly;
      r.packet.p_camera_target = frame.T_world_camera.inverse() * T_world_hand.translation();
      r.reason = "robot hand is inside the hand cluster: object detection bypassed (003 5a)";
      return r;
    }
  }

  // Step 5b: cut the forearm away (behind the wrist), fit a tight box around the rest.
  const double cut_z = p_world_wrist
                           ? (T_world_hand.inverse() * *p_world_wrist).z() - params_.wrist_margin_m
                           : -params_.wrist_cut_m;
  kept_.clear();
  for (auto& a : axis_)
    a.clear();
  for (int i = 0; i < n; ++i) {
    if (sets_.find(i) != hand_root || points_[i].p_box.z() < cut_z)
      continue;
    kept_.push_back(i);
    for (int k = 0; k < 3; ++k)
      axis_[k].push_back(points_[i].p_box[k]);
  }
  if (static_cast<int>(kept_.size()) < params_.min_box_points) {
    r.reason = "only " + std::to_string(kept_.size()) + " points of the hand beyond the wrist";
    return r;
  }
  for (int k = 0; k < 3; ++k) {
    r.min_h[k] = quantile(axis_[k], params_.tight_quantile);
    r.max_h[k] = quantile(axis_[k], 1.0 - params_.tight_quantile);
  }
  r.height_m = r.max_h.y() - r.min_h.y();

  // Features over the pixels of the points in the tight box.
  std::array<int, kColourFeatures> hist{};
  int count = 0;
  int u0 = depth_.cols, v0 = depth_.rows, u1 = -1, v1 = -1;
  for (const int i : kept_) {
    const BoxPoint& p = points_[i];
    if ((p.p_box.array() < r.min_h.array()).any() || (p.p_box.array() > r.max_h.array()).any())
      continue;
    const cv::Vec3b bgr = frame.bgr.at<cv::Vec3b>(p.v, p.u);
    ++hist[bgr[2] * kHistogramBins / 256];                       // R
    ++hist[kHistogramBins + bgr[1] * kHistogramBins / 256];      // G
    ++hist[2 * kHistogramBins + bgr[0] * kHistogramBins / 256];  // B
    ++count;
    u0 = std::min(u0, p.u);
    v0 = std::min(v0, p.v);
    u1 = std::max(u1, p.u);
    v1 = std::max(v1, p.v);
  }
  r.box_points = count;
  if (count < params_.min_box_points) {
    r.reason = "only " + std::to_string(count) + " points in the tight box";
    return r;
  }
  for (int k = 0; k < kColourFeatures; ++k)
    r.features.values[k] = static_cast<float>(hist[k]) / static_cast<float>(count);
  r.features.values[kColourFeatures] = static_cast<float>(r.height_m);
  r.has_features = true;
  r.roi_px = cv::Rect(cv::Point(u0, v0), cv::Point(u1 + 1, v1 + 1));
  r.packet.p_camera_target =
      frame.T_world_camera.inverse() * (T_world_hand * (0.5 * (r.min_h + r.max_h)));
  // Whether anything is held in the box is the classifier's call (HeldObjectClassifier).
  r.packet.status = VisionStatus::HandOnly;
  return r;
}

}  // namespace handover::vision::herb
