#include "engine/vision/wrist/wrist_model_detector.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/vision/frame_check.h"

namespace handover::vision {

namespace {

constexpr double kBin_m = 0.01;  // depth histogram bins for the nearest surfaces
constexpr int kMaxLevels = 3;    // nearest surfaces tried before giving up
constexpr double kLevelSkip_m = 0.10;
/// Plain connectivity inside the depth window: the forearm meets the hand at an occlusion
/// (the hand held toward the camera hides the wrist), so the region must not break there;
/// the cross-sections themselves stop at depth jumps.
constexpr DepthJump kNoJump{1e3, 0.0};
constexpr int kMinRegionPx = 100;
constexpr int kMinPatchPx = 15;
constexpr int kSmoothKernel = 7;  // px: the tracking point's depth averages ~50 readings

double sectionLength(const std::vector<ArmSection>& s, int begin, int end, double fx) {
  double length = 0.0;
  for (int j = begin + 1; j <= end; ++j)
    length += (s[j].s_px - s[j - 1].s_px) * s[j].depth_m / fx;
  return length;
}

}  // namespace

WristModelDetector::WristModelDetector(WristParams params) : params_(std::move(params)) {}

WristDetection& WristModelDetector::fail(VisionStatus status, std::string reason) {
  out_.packet.status = status;
  out_.packet.p_camera_target.setZero();
  out_.reason = std::move(reason);
  return out_;
}

const WristDetection& WristModelDetector::detect(const RgbdFrame& frame) {
  out_.stamp_s = frame.stamp_s;
  out_.packet.time_dif_s = have_last_ ? frame.stamp_s - last_stamp_s_ : 0.0;
  out_.reason.clear();
  out_.grasp = GraspArea{};
  out_.sections = out_.forearm_sections = 0;
  out_.forearm_length_m = 0.0;
  out_.wrist_px = {};
  wrist_ = -1;
  const std::string bad = checkFrame(frame, FrameNeeds::Depth);
  if (!bad.empty()) {
    out_.object_mask.release();
    out_.hand_mask.release();
    out_.forearm_mask.release();
    return fail(VisionStatus::InvalidInput, bad);
  }
  last_stamp_s_ = frame.stamp_s;
  have_last_ = true;
  const cv::Size size = frame.depth_m.size();
  out_.object_mask.create(size);
  out_.hand_mask.create(size);
  out_.forearm_mask.create(size);
  out_.object_mask.setTo(0);
  out_.hand_mask.setTo(0);
  out_.forearm_mask.setTo(0);
  if (sanitizeDepth(frame.depth_m, depth_) == 0)
    return fail(VisionStatus::InvalidInput, "depth has no valid reading (all zero or NaN)");
  const CameraIntrinsics& K = frame.intrinsics;
  if (!findArm(K))
    return fail(VisionStatus::Lost,
                "no forearm: no region whose cross-sections are stably "
                "convex (a2 > 0, 000 Eq. 3)");
  splitHandAndObject(K);
  finish(K);
  return out_;
}

bool WristModelDetector::findArm(const CameraIntrinsics& K) {
  const WristParams& p = params_;
  const int bins = static_cast<int>(std::ceil((p.max_range_m - p.min_range_m) / kBin_m));
  histogram_.assign(bins, 0);
  for (int v = 0; v < depth_.rows; ++v) {
    const float* z = depth_.ptr<float>(v);
    for (int u = 0; u < depth_.cols; ++u) {
      const int b = static_cast<int>((z[u] - p.min_range_m) / kBin_m);
      if (z[u] >= p.min_range_m && b >= 0 && b < bins)
        ++histogram_[b];
    }
  }
  double skip_below = 0.0;
  for (int level = 0; level < kMaxLevels; ++level) {
    // The nearest surface (beyond the ones tried) big enough to be a hand or an object.
    double z_near = -1.0;
    for (int b = 0; b < bins; ++b) {
      const double z = p.min_range_m + (b + 0.5) * kBin_m;
      if (z >= skip_below && histogram_[b] * z * z / (K.fx * K.fy) >= p.near_surface_m2) {
        z_near = p.min_range_m + b * kBin_m;
        break;
      }
    }
    if (z_near < 0.0)
      return false;
    skip_below = z_near + kLevelSkip_m;
    regions_.label(depth_, z_near, z_near + p.depth_window_m, kNoJump, kMinRegionPx);
    int best_label = 0;
    double best_length = 0.0;
    for (const DepthComponent& c : regions_.components()) {
      if (c.areaM2(K.fx) < p.min_region_m2)
        continue;
      cv::compare(regions_.labels(), c.label, region_, cv::CMP_EQ);
      scanner_.estimateAxis(region_, depth_, K);
      const auto& s = scanner_.scan(region_, depth_, K, p);
      const int wrist = scanner_.findWrist(p);
      if (wrist < 0)
        continue;
      const double length = sectionLength(s, scanner_.forearmBegin(), wrist, K.fx);
      if (length > best_length) {
        best_length = length;
        best_label = c.label;
      }
    }
    if (best_label == 0)
      continue;
    cv::compare(regions_.labels(), best_label, region_, cv::CMP_EQ);
    scanner_.estimateAxis(region_, depth_, K);
    scanner_.scan(region_, depth_, K, p);
    wrist_ = scanner_.findWrist(p);
    out_.forearm_length_m = best_length;
    return wrist_ >= 0;
  }
  return false;
}

void WristModelDetector::splitHandAndObject(const CameraIntrinsics& K) {
  const WristParams& p = params_;
  const std::vector<ArmSection>& s = scanner_.sections();
  const int begin = scanner_.forearmBegin();
  out_.sections = static_cast<int>(s.size());
  out_.forearm_sections = wrist_ - begin + 1;
  out_.wrist_px = {s[wrist_].end0_px, s[wrist_].end1_px};

  // The forearm: the runs of its convex cross-sections.
  for (int i = begin; i <= wrist_; ++i)
    cv::line(out_.forearm_mask, s[i].end0_px, s[i].end1_px, cv::Scalar(255), 2);
  // Beyond the wrist: the rest of the region in front of the forearm's end (the arm recedes
  // from the hand; what lies behind the wrist's depth is arm or body).
  double wrist_z = 0.0;
  int n = 0;
  for (int i = std::max(begin, wrist_ - 4); i <= wrist_; ++i, ++n)
    wrist_z += s[i].depth_m;
  wrist_z /= std::max(1, n);
  const float z_limit = static_cast<float>(wrist_z + 0.03);
  beyond_.create(region_.size());
  for (int v = 0; v < region_.rows; ++v) {
    const unsigned char* r = region_.ptr<unsigned char>(v);
    const unsigned char* f = out_.forearm_mask.ptr<unsigned char>(v);
    const float* z = depth_.ptr<float>(v);
    unsigned char* b = beyond_.ptr<unsigned char>(v);
    for (int u = 0; u < region_.cols; ++u)
      b[u] = r[u] != 0 && f[u] == 0 && z[u] < z_limit ? 255 : 0;
  }

  // What continues the forearm in depth at its own distance is more forearm (the part the
  // hand half hides); the hand is held toward the camera, in front of the wrist.
  masked_depth_.create(depth_.size());
  masked_depth_.setTo(0.f);
  depth_.copyTo(masked_depth_, beyond_);
  const DepthJump fine{p.finger_relief_m * 0.75, 0.004};
  patches_.label(masked_depth_, p.min_range_m, p.max_range_m, fine, kMinPatchPx);
  patch_area_.assign(patches_.components().size() + 1, 0.0);
  for (const DepthComponent& pc : patches_.components())
    patch_area_[pc.label] = pc.meanZ() > wrist_z - 0.02 ? -1.0 : 1.0;  // −1: forearm remnant
  for (int v = 0; v < depth_.rows; ++v) {
    const int* l = patches_.labels().ptr<int>(v);
    unsigned char* b = beyond_.ptr<unsigned char>(v);
    for (int u = 0; u < depth_.cols; ++u)
      b[u] = l[u] != 0 && patch_area_[l[u]] > 0.0 ? 255 : 0;
  }

  // The object's surface: a quadric z(X, Y) fitted to what lies beyond the wrist, trimmed of
  // what stands in front of it. Fingers and palm hold the object from the front and the side
  // (000 Fig. 4b), so they are nearer than its surface by a finger's thickness; each pass
  // drops what is nearer than the fit by more than finger_relief_m and refits the rest.
  Eigen::Matrix<double, 6, 1> coef = Eigen::Matrix<double, 6, 1>::Zero();
  auto basis = [&](int u, int v) {
    const double X = (u - K.cx) / K.fx, Y = (v - K.cy) / K.fy;  // ray slopes: z-free
    Eigen::Matrix<double, 6, 1> b;
    b << 1.0, X, Y, X * X, X * Y, Y * Y;
    return b;
  };
  bool have_fit = false;
  for (int pass = 0; pass < 5; ++pass) {
    Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
    int used = 0;
    for (int v = 0; v < depth_.rows; v += 2) {
      const unsigned char* b = beyond_.ptr<unsigned char>(v);
      const float* z = depth_.ptr<float>(v);
      for (int u = 0; u < depth_.cols; u += 2) {
        if (b[u] == 0)
          continue;
        const Eigen::Matrix<double, 6, 1> phi = basis(u, v);
        if (have_fit && z[u] < coef.dot(phi) - p.finger_relief_m)
          continue;
        M.selfadjointView<Eigen::Lower>().rankUpdate(phi);
        rhs += phi * z[u];
        ++used;
      }
    }
    if (used < 12)
      break;
    M = M.selfadjointView<Eigen::Lower>();
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(M);
    if (ldlt.info() != Eigen::Success)
      break;
    coef = ldlt.solve(rhs);
    have_fit = coef.allFinite();
    if (!have_fit)
      break;
  }
  for (int v = 0; v < depth_.rows; ++v) {
    const unsigned char* b = beyond_.ptr<unsigned char>(v);
    const float* z = depth_.ptr<float>(v);
    unsigned char* h = out_.hand_mask.ptr<unsigned char>(v);
    unsigned char* o = out_.object_mask.ptr<unsigned char>(v);
    for (int u = 0; u < depth_.cols; ++u) {
      if (b[u] == 0)
        continue;
      const bool in_front = !have_fit || z[u] < coef.dot(basis(u, v)) - p.finger_relief_m;
      (in_front ? h : o)[u] = 255;
    }
  }
}

void WristModelDetector::finish(const CameraIntrinsics& K) {
  const WristParams& p = params_;
  // Object size on a plane facing the camera at its depth.
  double object_m2 = 0.0;
  Eigen::Vector3d hand_sum = Eigen::Vector3d::Zero();
  int hand_n = 0;
  for (int v = 0; v < depth_.rows; ++v) {
    const float* z = depth_.ptr<float>(v);
    const unsigned char* o = out_.object_mask.ptr<unsigned char>(v);
    const unsigned char* h = out_.hand_mask.ptr<unsigned char>(v);
    for (int u = 0; u < depth_.cols; ++u) {
      const double a = double(z[u]) * z[u] / (K.fx * K.fy);
      if (o[u] != 0)
        object_m2 += a;
      if (h[u] != 0) {
        hand_sum += K.backproject(u, v, z[u]);
        ++hand_n;
      }
    }
  }
  if (object_m2 >= p.min_object_m2) {
    // Eq. 5 takes the nearest point of the grasp area: on raw Kinect depth that is the most
    // negative noise sample, so the depth is averaged inside the object first.
    const cv::Size k(kSmoothKernel, kSmoothKernel);
    out_.object_mask.convertTo(weight_, CV_8U, 1.0 / 255.0);
    masked_depth_.setTo(0.f);
    depth_.copyTo(masked_depth_, out_.object_mask);
    cv::boxFilter(masked_depth_, sum_z_, CV_32F, k, cv::Point(-1, -1), false);
    cv::boxFilter(weight_, sum_w_, CV_32F, k, cv::Point(-1, -1), false);
    object_depth_.create(depth_.size());
    for (int v = 0; v < depth_.rows; ++v) {
      const unsigned char* o = out_.object_mask.ptr<unsigned char>(v);
      const float* sz = sum_z_.ptr<float>(v);
      const float* sw = sum_w_.ptr<float>(v);
      float* d = object_depth_.ptr<float>(v);
      for (int u = 0; u < depth_.cols; ++u)
        d[u] = o[u] != 0 && sw[u] > 0.5f ? sz[u] / sw[u] : 0.f;
    }
    out_.grasp = measureGraspArea(out_.object_mask, object_depth_, K, p.gripper, grasp_ws_);
    out_.packet.status = VisionStatus::ObjectSegmented;
    out_.packet.p_camera_target =
        out_.grasp.tracking_px.x >= 0.0 ? out_.grasp.p_camera_tracking : out_.grasp.p_camera_centre;
    if (out_.grasp.tracking_px.x < 0.0)
      out_.reason = "object wider than the gripper everywhere: no grasp area (000 Eq. 4)";
    return;
  }
  // Nothing held (or too small to be an object): the object pixels belong to the hand.
  cv::bitwise_or(out_.hand_mask, out_.object_mask, out_.hand_mask);
  out_.object_mask.setTo(0);
  if (hand_n == 0) {
    fail(VisionStatus::Lost, "forearm found but nothing beyond the wrist");
    return;
  }
  out_.packet.status = VisionStatus::HandOnly;
  out_.packet.p_camera_target = hand_sum / hand_n;
}

}  // namespace handover::vision
