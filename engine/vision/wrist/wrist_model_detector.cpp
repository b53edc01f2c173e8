#include "engine/vision/wrist/wrist_model_detector.h"

#include <Eigen/Core>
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
constexpr int kMinRegionPx = 25;
/// Readings of a 2×2 block this much behind its nearest are another surface (noise at 1.2 m:
/// σ = 2 mm, a disparity step 4 mm).
constexpr double kBlockSpread_m = 0.012;  // half-resolution pixels
constexpr int kMinPiecePx = 3;
/// Pieces of the object's face split off by fingers count when at least this fraction of the
/// largest piece and next to it (half-resolution pixels).
constexpr double kPieceFraction = 0.1;
constexpr int kPieceReachPx = 4;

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
  out_.packet.time_dif_s = clock_.tick(frame.stamp_s);
  out_.reason.clear();
  out_.grasp = GraspArea{};
  out_.sections = out_.forearm_sections = 0;
  out_.forearm_length_m = 0.0;
  out_.wrist_px = {};
  out_.object_surface = SurfaceModel{};
  wrist_ = -1;
  const std::string bad = checkFrame(frame, FrameNeeds::Depth);
  if (!bad.empty()) {
    out_.object_mask.release();
    out_.hand_mask.release();
    out_.forearm_mask.release();
    return fail(VisionStatus::InvalidInput, bad);
  }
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
  halve(K);
  if (!findArm())
    return fail(VisionStatus::Lost,
                "no forearm: no region whose cross-sections are stably "
                "convex (a2 > 0, 000 Eq. 3)");
  collectBeyondWrist();
  const bool object = segmentObject(K);
  paintFullResolution(K);
  if (object) {
    finish(K);
    return out_;
  }
  // Nothing held (or too small to be an object): what lies beyond the wrist is the hand.
  Eigen::Vector3d hand_sum = Eigen::Vector3d::Zero();
  int hand_n = 0;
  for (int v = beyond_box_.y; v < beyond_box_.y + beyond_box_.height; ++v) {
    const unsigned char* b = beyond_.ptr<unsigned char>(v);
    const float* z = half_.ptr<float>(v);
    for (int u = beyond_box_.x; u < beyond_box_.x + beyond_box_.width; ++u) {
      if (b[u] != 0 && z[u] > 0.f) {
        hand_sum += K2_.backproject(u, v, z[u]);
        ++hand_n;
      }
    }
  }
  if (hand_n == 0)
    return fail(VisionStatus::Lost, "forearm found but nothing beyond the wrist");
  out_.packet.status = VisionStatus::HandOnly;
  out_.packet.p_camera_target = hand_sum / hand_n;
  return out_;
}

void WristModelDetector::halve(const CameraIntrinsics& K) {
  const int rows = depth_.rows / 2, cols = depth_.cols / 2;
  half_.create(rows, cols);
  for (int v = 0; v < rows; ++v) {
    const float* z0 = depth_.ptr<float>(2 * v);
    const float* z1 = depth_.ptr<float>(2 * v + 1);
    float* h = half_.ptr<float>(v);
    for (int u = 0; u < cols; ++u) {
      // Mean of the readings near the block's nearest one: a block straddling a silhouette
      // takes the front surface, never a phantom depth between it and the background.
      const float r[4] = {z0[2 * u], z0[2 * u + 1], z1[2 * u], z1[2 * u + 1]};
      float nearest = 1e9f;
      for (const float z : r)
        if (z > 0.f)
          nearest = std::min(nearest, z);
      const float limit = nearest + static_cast<float>(kBlockSpread_m);
      float sum = 0.f;
      int n = 0;
      for (const float z : r)
        if (z > 0.f && z <= limit) {
          sum += z;
          ++n;
        }
      h[u] = n > 0 ? sum / float(n) : 0.f;
    }
  }
  // The half-resolution pixel i covers full pixels 2i and 2i + 1: its centre is 2i + 0.5.
  K2_ = K;
  K2_.width = cols;
  K2_.height = rows;
  K2_.fx = K.fx / 2;
  K2_.fy = K.fy / 2;
  K2_.cx = (K.cx - 0.5) / 2;
  K2_.cy = (K.cy - 0.5) / 2;
}

void WristModelDetector::selectRegion(const DepthComponent& c) {
  region_.create(half_.size());
  region_.setTo(0);
  region_box_ = c.bbox;
  for (int v = c.bbox.y; v < c.bbox.y + c.bbox.height; ++v) {
    const int* l = regions_.labels().ptr<int>(v);
    unsigned char* r = region_.ptr<unsigned char>(v);
    for (int u = c.bbox.x; u < c.bbox.x + c.bbox.width; ++u)
      r[u] = l[u] == c.label ? 255 : 0;
  }
}

bool WristModelDetector::findArm() {
  const WristParams& p = params_;
  const int bins = static_cast<int>(std::ceil((p.max_range_m - p.min_range_m) / kBin_m));
  histogram_.assign(bins, 0);
  for (int v = 0; v < half_.rows; ++v) {
    const float* z = half_.ptr<float>(v);
    for (int u = 0; u < half_.cols; ++u) {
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
      if (z >= skip_below && histogram_[b] * z * z / (K2_.fx * K2_.fy) >= p.near_surface_m2) {
        z_near = p.min_range_m + b * kBin_m;
        break;
      }
    }
    if (z_near < 0.0)
      return false;
    skip_below = z_near + kLevelSkip_m;
    regions_.label(half_, z_near, z_near + p.depth_window_m, kNoJump, kMinRegionPx);
    const DepthComponent* best = nullptr;
    double best_length = 0.0;
    bool best_border = false, best_flipped = false;
    for (const DepthComponent& c : regions_.components()) {
      if (c.areaM2(K2_.fx) < p.min_region_m2)
        continue;
      selectRegion(c);
      scanner_.estimateAxis(region_, half_, K2_, c.bbox);
      const auto& s = scanner_.scan(region_, half_, K2_, p, c.bbox);
      int wrist = scanner_.findWrist(p);
      // The hand is held out toward the camera (000 Fig. 5): a run that gets deeper toward its
      // "wrist" runs from the hand up the forearm (the axis was oriented toward a flat palm
      // seen edge-on, say), so the arm is scanned the other way round.
      const bool flipped = wrist >= 0 && !recedesToElbow(wrist);
      if (flipped) {
        scanner_.flipAxis();
        scanner_.scan(region_, half_, K2_, p, c.bbox);
        wrist = scanner_.findWrist(p);
      }
      if (wrist < 0 || !recedesToElbow(wrist))
        continue;
      const double length = sectionLength(s, scanner_.forearmBegin(), wrist, K2_.fx);
      // A region that runs out of the frame is a table or the like rather than a hand held
      // out in free space: such regions only count when no other one has a forearm.
      const cv::Rect& b = c.bbox;
      const bool border =
          b.x == 0 || b.y == 0 || b.x + b.width == half_.cols || b.y + b.height == half_.rows;
      if (best == nullptr || (best_border && !border) ||
          (best_border == border && length > best_length)) {
        best_length = length;
        best_border = border;
        best_flipped = flipped;
        best = &c;
      }
    }
    if (best == nullptr)
      continue;
    selectRegion(*best);
    scanner_.estimateAxis(region_, half_, K2_, best->bbox);
    if (best_flipped)
      scanner_.flipAxis();
    scanner_.scan(region_, half_, K2_, p, best->bbox);
    wrist_ = scanner_.findWrist(p);
    out_.forearm_length_m = best_length;
    return wrist_ >= 0;
  }
  return false;
}

bool WristModelDetector::recedesToElbow(int wrist) const {
  const std::vector<ArmSection>& s = scanner_.sections();
  return s[wrist].depth_m <= s[scanner_.forearmBegin()].depth_m + params_.max_forearm_approach_m;
}

void WristModelDetector::collectBeyondWrist() {
  const WristParams& p = params_;
  const std::vector<ArmSection>& s = scanner_.sections();
  const int begin = scanner_.forearmBegin();
  out_.sections = static_cast<int>(s.size());
  out_.forearm_sections = wrist_ - begin + 1;
  out_.wrist_px = {s[wrist_].end0_px * 2.f + cv::Point2f(0.5f, 0.5f),
                   s[wrist_].end1_px * 2.f + cv::Point2f(0.5f, 0.5f)};
  for (int i = begin; i <= wrist_; ++i)
    cv::line(out_.forearm_mask, s[i].end0_px * 2.f, s[i].end1_px * 2.f, cv::Scalar(255), 3);

  // Beyond the wrist: the hand is held out toward the camera, in front of its wrist, and
  // the object stands in it. So: what lies past the wrist's cross-section along the arm and
  // not behind the wrist (what is, is arm or body), and, anywhere in the region, what is
  // clearly nearer than the wrist (an upright object may rise back over the forearm).
  wrist_z_ = 0.0;
  int n = 0;
  for (int i = std::max(begin, wrist_ - 4); i <= wrist_; ++i, ++n)
    wrist_z_ += s[i].depth_m;
  wrist_z_ /= std::max(1, n);
  const float z_limit = static_cast<float>(wrist_z_ + p.beyond_depth_margin_m);
  const float z_front = static_cast<float>(wrist_z_ - p.in_front_of_wrist_m);
  const ArmAxis& axis = scanner_.axis();
  const float s_wrist = s[wrist_].s_px;
  beyond_.create(half_.size());
  beyond_.setTo(0);
  samples_.clear();
  int u0 = half_.cols, v0 = half_.rows, u1 = -1, v1 = -1;
  for (int v = region_box_.y; v < region_box_.y + region_box_.height; ++v) {
    const unsigned char* r = region_.ptr<unsigned char>(v);
    const float* z = half_.ptr<float>(v);
    unsigned char* b = beyond_.ptr<unsigned char>(v);
    for (int u = region_box_.x; u < region_box_.x + region_box_.width; ++u) {
      if (r[u] == 0 || z[u] >= z_limit)
        continue;
      const cv::Point2f d(float(u) - axis.origin_px.x, float(v) - axis.origin_px.y);
      if (d.dot(axis.dir) <= s_wrist && !(z[u] > 0.f && z[u] < z_front))
        continue;
      b[u] = 255;
      u0 = std::min(u0, u);
      u1 = std::max(u1, u);
      v0 = std::min(v0, v);
      v1 = std::max(v1, v);
      if (z[u] <= 0.f)
        continue;
      const double zz = z[u];
      const double tol = p.surface_tol_base_m + p.surface_tol_per_z2 * zz * zz;
      SurfaceSample sample;
      sample.X = static_cast<float>((u - K2_.cx) / K2_.fx);
      sample.Y = static_cast<float>((v - K2_.cy) / K2_.fy);
      sample.w = static_cast<float>(1.0 / zz);
      sample.tol_w = static_cast<float>(p.fit_tol_fraction * tol / (zz * zz));
      sample.behind_w = static_cast<float>(p.behind_surface_m / (zz * zz));
      samples_.push_back(sample);
    }
  }
  beyond_box_ = u1 >= 0 ? cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1) : cv::Rect();
}

bool WristModelDetector::segmentObject(const CameraIntrinsics& K) {
  const WristParams& p = params_;
  object_half_.create(half_.size());
  object_half_.setTo(0);
  object_box_ = cv::Rect();
  const SurfaceModel& m = fitter_.fit(samples_, p.surface);
  if (!m.ok)
    return false;
  // The surface's inliers, in connected pieces: the object's face is the largest, and what
  // the fingers split off from it next to it.
  inlier_depth_.create(half_.size());
  inlier_depth_.setTo(0.f);
  const cv::Rect& bb = beyond_box_;
  for (int v = bb.y; v < bb.y + bb.height; ++v) {
    const unsigned char* b = beyond_.ptr<unsigned char>(v);
    const float* z = half_.ptr<float>(v);
    float* d = inlier_depth_.ptr<float>(v);
    const double Y = (v - K2_.cy) / K2_.fy;
    for (int u = bb.x; u < bb.x + bb.width; ++u) {
      if (b[u] == 0 || z[u] <= 0.f)
        continue;
      const double zz = z[u];
      const double tol = p.surface_tol_base_m + p.surface_tol_per_z2 * zz * zz;
      if (std::abs(m.inverseDepth((u - K2_.cx) / K2_.fx, Y) - 1.0 / zz) < tol / (zz * zz))
        d[u] = z[u];
    }
  }
  pieces_.label(inlier_depth_, p.min_range_m, p.max_range_m, kNoJump, kMinPiecePx);
  const DepthComponent* largest = nullptr;
  for (const DepthComponent& c : pieces_.components())
    if (largest == nullptr || c.area_px > largest->area_px)
      largest = &c;
  if (largest == nullptr)
    return false;
  keep_.assign(pieces_.components().size() + 2, 0);
  cv::Rect near_box(largest->bbox.x - kPieceReachPx, largest->bbox.y - kPieceReachPx,
                    largest->bbox.width + 2 * kPieceReachPx,
                    largest->bbox.height + 2 * kPieceReachPx);
  double area_m2 = 0.0;
  cv::Rect box;
  for (const DepthComponent& c : pieces_.components()) {
    if (&c != largest &&
        (c.area_px < kPieceFraction * largest->area_px || (c.bbox & near_box).area() == 0))
      continue;
    keep_[c.label] = 1;
    area_m2 += c.areaM2(K2_.fx);
    box = box.area() == 0 ? c.bbox : (box | c.bbox);
  }
  if (area_m2 < p.min_object_m2)
    return false;
  // Too short to be held upright between the fingers: the edge of an empty flat palm (seen
  // from the side it is 1–2 cm tall) or the wrist's end, not an object.
  const double w_centre = m.inverseDepth((box.x + 0.5 * box.width - K2_.cx) / K2_.fx,
                                         (box.y + 0.5 * box.height - K2_.cy) / K2_.fy);
  if (!(w_centre > 0.0) || box.height / (w_centre * K2_.fy) < p.min_object_height_m)
    return false;
  for (int v = box.y; v < box.y + box.height; ++v) {
    const int* l = pieces_.labels().ptr<int>(v);
    unsigned char* o = object_half_.ptr<unsigned char>(v);
    for (int u = box.x; u < box.x + box.width; ++u)
      o[u] = l[u] != 0 && keep_[l[u]] != 0 ? 255 : 0;
  }
  object_box_ = cv::Rect(2 * box.x - 4, 2 * box.y - 4, 2 * box.width + 8, 2 * box.height + 8) &
                cv::Rect(0, 0, K.width, K.height);
  out_.object_surface = m;
  return true;
}

void WristModelDetector::paintFullResolution(const CameraIntrinsics& K) {
  const WristParams& p = params_;
  const SurfaceModel& m = out_.object_surface;
  object_depth_.create(depth_.size());
  const int hr = half_.rows, hc = half_.cols;
  // The object: full-resolution pixels next to a half-resolution object pixel whose own
  // reading lies on the fitted face; holes take their half-resolution pixel's verdict.
  for (int v = object_box_.y; v < object_box_.y + object_box_.height; ++v) {
    const float* z = depth_.ptr<float>(v);
    unsigned char* o = out_.object_mask.ptr<unsigned char>(v);
    float* d = object_depth_.ptr<float>(v);
    const int hv = std::min(v / 2, hr - 1);
    const double Y = (v - K.cy) / K.fy;
    for (int u = object_box_.x; u < object_box_.x + object_box_.width; ++u) {
      const int hu = std::min(u / 2, hc - 1);
      const bool parent = object_half_(hv, hu) != 0;
      bool near = parent;
      for (int dv = -1; dv <= 1 && !near; ++dv)
        for (int du = -1; du <= 1 && !near; ++du) {
          const int y = hv + dv, x = hu + du;
          near = y >= 0 && x >= 0 && y < hr && x < hc && object_half_(y, x) != 0;
        }
      if (!near || (!parent && beyond_(hv, hu) == 0 && half_(hv, hu) > 0.f))
        continue;
      const double w = m.inverseDepth((u - K.cx) / K.fx, Y);
      if (z[u] > 0.f) {
        const double zz = z[u];
        const double tol =
            p.full_res_tol_factor * (p.surface_tol_base_m + p.surface_tol_per_z2 * zz * zz);
        if (std::abs(w - 1.0 / zz) >= tol / (zz * zz))
          continue;
      } else if (!parent) {
        continue;
      }
      o[u] = 255;
      d[u] = w > 0.0 ? static_cast<float>(1.0 / w) : 0.f;
    }
  }
  // The sides: a cylinder's receding side off the fitted face, a thumb on it beyond the side.
  if (object_box_.area() > 0) {
    const int grow =
        2 + static_cast<int>(std::ceil(p.silhouette.max_grow_m * K.fx / p.min_range_m));
    object_box_ = cv::Rect(object_box_.x - grow, object_box_.y, object_box_.width + 2 * grow,
                           object_box_.height) &
                  cv::Rect(0, 0, K.width, K.height);
    silhouette_.refine(out_.object_mask, object_depth_, depth_, object_box_, K, p.silhouette);
  }
  // The hand: the rest beyond the wrist.
  const cv::Rect hand_box =
      cv::Rect(2 * beyond_box_.x, 2 * beyond_box_.y, 2 * beyond_box_.width, 2 * beyond_box_.height);
  for (int v = hand_box.y; v < hand_box.y + hand_box.height; ++v) {
    const unsigned char* b = beyond_.ptr<unsigned char>(v / 2);
    const unsigned char* o = out_.object_mask.ptr<unsigned char>(v);
    unsigned char* h = out_.hand_mask.ptr<unsigned char>(v);
    for (int u = hand_box.x; u < hand_box.x + hand_box.width; ++u)
      h[u] = b[u / 2] != 0 && o[u] == 0 ? 255 : 0;
  }
}

void WristModelDetector::finish(const CameraIntrinsics& K) {
  // Eq. 4–5 on the object's box only, with the fitted face's depth: Eq. 5's nearest point of
  // raw Kinect depth would be its most negative noise sample.
  CameraIntrinsics K_box = K;
  K_box.cx -= object_box_.x;
  K_box.cy -= object_box_.y;
  out_.grasp = measureGraspArea(out_.object_mask(object_box_), object_depth_(object_box_), K_box,
                                params_.gripper, grasp_ws_);
  const bool has_band = out_.grasp.band_px.area() > 0;
  if (has_band) {
    out_.grasp.tracking_px += cv::Point2d(object_box_.x, object_box_.y);
    out_.grasp.band_px += cv::Point(object_box_.x, object_box_.y);
  }
  out_.packet.status = VisionStatus::ObjectSegmented;
  out_.packet.p_camera_target =
      has_band ? out_.grasp.p_camera_tracking : out_.grasp.p_camera_centre;
  if (!has_band)
    out_.reason = "object wider than the gripper everywhere: no grasp area (000 Eq. 4)";
}

}  // namespace handover::vision
