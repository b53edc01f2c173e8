#include "engine/vision/surface/surface_object_detector.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>
#include <stdexcept>

#include "engine/vision/frame_check.h"
#include "engine/vision/surface/quad_checks.h"

namespace handover::vision {
namespace {

constexpr int kKnn = 4;               // neighbours searched: the nearest and its rivals
constexpr double kSameSpotPx = 12.0;  // database keypoints closer than this are one spot

/// Two database keypoints are one spot of the print: the same place in one view (another scale
/// of it). Each face pair of a box wears its own print (sim/render/box_net.h), so keypoints of
/// different views are rivals.
bool sameSpot(const ObjectView& a, std::size_t fa, const ObjectView& b, std::size_t fb) {
  return &a == &b && cv::norm(a.keypoints_px[fa] - b.keypoints_px[fb]) <= kSameSpotPx;
}

Eigen::Vector3d ray(const CameraIntrinsics& K, double u, double v) {
  return {(u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0};
}

cv::Point2f apply(const cv::Matx33d& H, const cv::Point2f& p) {
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
  return {static_cast<float>(q[0] / q[2]), static_cast<float>(q[1] / q[2])};
}

/// The plane's axes in the camera frame from H = K [r1 r2 t] (up to scale, per axis since the
/// database image's pixel size is not needed): r1 along the database image's x, r2 along y.
void planeAxes(const cv::Matx33d& H, const CameraIntrinsics& K, Eigen::Vector3d& r1,
               Eigen::Vector3d& r2) {
  Eigen::Matrix3d Kinv;
  Kinv << 1.0 / K.fx, 0, -K.cx / K.fx, 0, 1.0 / K.fy, -K.cy / K.fy, 0, 0, 1;
  Eigen::Matrix3d h;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      h(r, c) = H(r, c);
  const Eigen::Matrix3d m = Kinv * h;
  const double sign = m(2, 2) >= 0.0 ? 1.0 : -1.0;  // the face is in front: t.z > 0
  r1 = (sign * m.col(0)).normalized();
  r2 = (sign * m.col(1)).normalized();
}

}  // namespace

SurfaceObjectDetector::SurfaceObjectDetector(std::shared_ptr<const ObjectDatabase> database,
                                             SurfaceParams params)
    : database_(std::move(database)),
      params_(params),
      sift_(makeSift(params_.sift, params_.max_frame_features)),
      clahe_(cv::createCLAHE(params_.clahe_clip > 0.0 ? params_.clahe_clip : 1.0)) {
  if (!database_)
    throw std::invalid_argument("SurfaceObjectDetector needs an object database");
}

void SurfaceObjectDetector::setTarget(std::string_view id_or_name) {
  const ObjectEntry* entry = database_->find(id_or_name);
  if (entry == nullptr)
    throw std::invalid_argument("object '" + std::string(id_or_name) +
                                "' is not in the object database");
  target_ = entry;
  box_size_ = boxSizeOf(*entry);
  solid_target_ = solidTargetOf(*entry, *database_);
  // A print's median colour is not what a view of it shows (a box's faces wear different
  // prints; measured up to 0.2 off on the spice jar's label): a printed object's solid is
  // recognised by its size alone.
  if (solid_target_ && entry->textured())
    solid_target_->chroma = cv::Vec3f(0, 0, 0);
  locked_ = false;
  match_db_.resize(entry->views.size());
  match_frame_.resize(entry->views.size());
  match_object_.resize(entry->views.size());
}

void SurfaceObjectDetector::reset() {
  locked_ = false;
  clock_.reset();
}

void SurfaceObjectDetector::fail(VisionStatus status, std::string reason) {
  result_.packet.status = status;
  result_.reason = std::move(reason);
  result_.has_position = false;
  result_.packet.p_camera_target.setZero();
  result_.p_camera_centre.setZero();
  locked_ = false;
}

cv::Rect SurfaceObjectDetector::searchRegion() const {
  const std::vector<cv::Point2f> quad(result_.corners_px.begin(), result_.corners_px.end());
  cv::Rect box = cv::boundingRect(quad);
  const int gx = std::max(40, static_cast<int>(box.width * params_.roi_margin));
  const int gy = std::max(40, static_cast<int>(box.height * params_.roi_margin));
  box -= cv::Point(gx, gy);
  box += cv::Size(2 * gx, 2 * gy);
  return box & cv::Rect(0, 0, gray_.cols, gray_.rows);
}

const SurfaceDetection& SurfaceObjectDetector::detect(const RgbdFrame& frame) {
  result_.reason.clear();
  result_.tracking = false;
  result_.inliers = 0;
  result_.stamp_s = frame.stamp_s;
  result_.packet.time_dif_s = clock_.tick(frame.stamp_s);
  if (target_ == nullptr) {
    fail(VisionStatus::InvalidInput, "no target object set");
    return result_;
  }
  result_.object_id = target_->id;
  result_.object_name = target_->name;
  const bool with_depth = !frame.depth_m.empty();
  if (const std::string bad =
          checkFrame(frame, with_depth ? FrameNeeds::RgbAndDepth : FrameNeeds::Rgb);
      !bad.empty()) {
    fail(VisionStatus::InvalidInput, bad);
    return result_;
  }
  has_depth_ = with_depth && sanitizeDepth(frame.depth_m, depth_) > 0;
  R_world_camera_ = frame.T_world_camera.linear();
  result_.solid.reset();
  if (!target_->textured()) {
    // No print to match: the object's solid, from depth (every frame: nothing to track).
    locked_ = false;
    if (!solid_target_) {
      fail(VisionStatus::Lost, "object '" + target_->name + "' has neither features nor a solid");
    } else if (!has_depth_) {
      fail(VisionStatus::Lost, "an untextured object is found by depth, and this frame has none");
    } else {
      detectSolid(frame, depth_, *solid_target_, params_.solid, solid_ws_, result_);
      if (result_.packet.status != VisionStatus::ObjectOnSurface)
        locked_ = false;
    }
    return result_;
  }
  toDetectionGray(frame.bgr, gray_);

  bool ok = false;
  if (locked_ && lockedOnLabel()) {
    // A label: re-run the PnP search around the last silhouette (no KLT on a curved label).
    rois_.assign(1, searchRegion());
    ok = search(frame, rois_);
    result_.tracking = ok;
  } else if (locked_) {
    ok = track() && finish(frame);
    if (ok && ++frames_since_verify_ >= params_.verify_every_frames) {
      // Re-anchor on SIFT near the object: KLT drifts slowly; keep the track if SIFT fails.
      const cv::Matx33d tracked = H_;
      const int tracked_view = view_;
      const int tracked_inliers = result_.inliers;
      frames_since_verify_ = 0;
      rois_.assign(1, searchRegion());
      if (search(frame, rois_)) {
        reseed_ = true;
      } else {
        H_ = tracked;
        view_ = tracked_view;
        ok = finish(frame);
        result_.tracking = true;
        result_.inliers = tracked_inliers;
      }
    }
    if (!ok) {
      rois_.assign(1, searchRegion());
      ok = search(frame, rois_);
    }
  }
  if (!ok && has_depth_ && params_.use_candidate_regions &&
      findCandidateRegions(depth_, frame.intrinsics, params_.candidates, candidate_ws_, rois_) &&
      !rois_.empty())
    ok = search(frame, rois_);
  if (!ok) {
    rois_.assign(1, cv::Rect(0, 0, gray_.cols, gray_.rows));
    ok = search(frame, rois_);
  }
  if (!ok && has_depth_ && solid_target_ && params_.solid_fallback) {
    // No print matched (the dark preset leaves a print a few grey levels deep): the object's
    // solid, by its size (setTarget).
    const std::string sift_why = why_;
    detectSolid(frame, depth_, *solid_target_, params_.solid, solid_ws_, result_);
    if (result_.packet.status == VisionStatus::ObjectOnSurface) {
      locked_ = false;
      return result_;
    }
    why_ = sift_why + "; by its solid: " + result_.reason;
  }
  if (!ok) {
    fail(VisionStatus::Lost, why_);
    return result_;
  }
  if (has_depth_ && solid_target_ && params_.solid_fallback) {
    // A print matched where the object's solid is not — another object's print, or a pose
    // below the table (measured on the book in the dark: a "side" 0.45 m off, under the top) —
    // while the solid stands elsewhere: the solid is the object.
    detectSolid(frame, depth_, *solid_target_, params_.solid, solid_ws_, solid_check_);
    const SolidTarget& t = *solid_target_;
    const double reach_m =
        0.5 * std::sqrt(t.long_side_m * t.long_side_m + t.short_side_m * t.short_side_m +
                        t.height_m * t.height_m) +
        params_.solid_agree_m;
    if (solid_check_.packet.status == VisionStatus::ObjectOnSurface &&
        (solid_check_.p_camera_centre - result_.p_camera_centre).norm() > reach_m) {
      solid_check_.stamp_s = result_.stamp_s;
      solid_check_.packet.time_dif_s = result_.packet.time_dif_s;
      solid_check_.object_id = result_.object_id;
      solid_check_.object_name = result_.object_name;
      std::swap(result_, solid_check_);
      locked_ = false;
      return result_;
    }
  }
  if (lockedOnLabel()) {
    locked_ = true;
    return result_;
  }
  if (!result_.tracking || reseed_) {
    cv::buildOpticalFlowPyramid(gray_, pyramid_cur_,
                                cv::Size(params_.klt_window_px, params_.klt_window_px),
                                params_.klt_levels);
    seedTracks();
  }
  std::swap(pyramid_prev_, pyramid_cur_);
  locked_ = true;
  return result_;
}

bool SurfaceObjectDetector::search(const RgbdFrame& frame, const std::vector<cv::Rect>& rois) {
  // SIFT per region, keypoints in frame pixels, descriptors stacked.
  keypoints_.clear();
  int rows = 0;
  for (const cv::Rect& roi : rois) {
    if (roi.width < 16 || roi.height < 16)
      continue;
    if (params_.clahe_clip > 0.0) {
      const int tiles_x = std::max(1, roi.width / params_.clahe_tile_px);
      const int tiles_y = std::max(1, roi.height / params_.clahe_tile_px);
      clahe_->setTilesGridSize(cv::Size(tiles_x, tiles_y));
      clahe_->apply(gray_(roi), roi_gray_);
    } else {
      gray_(roi).copyTo(roi_gray_);
    }
    sift_->detectAndCompute(roi_gray_, cv::noArray(), roi_keypoints_, roi_descriptors_);
    if (roi_descriptors_.empty())
      continue;
    const cv::Point2f offset(static_cast<float>(roi.x), static_cast<float>(roi.y));
    for (cv::KeyPoint k : roi_keypoints_) {
      k.pt += offset;
      keypoints_.push_back(k);
    }
    if (rows == 0)
      roi_descriptors_.copyTo(descriptors_);
    else
      descriptors_.push_back(roi_descriptors_);
    rows += roi_descriptors_.rows;
  }
  if (rows < params_.min_matches) {
    why_ = "only " + std::to_string(rows) + " SIFT features in the search region";
    return false;
  }
  target_->index->knnSearch(descriptors_.rowRange(0, rows), knn_indices_, knn_dists_, kKnn,
                            cv::flann::SearchParams(params_.flann_checks));
  for (std::size_t v = 0; v < match_db_.size(); ++v) {
    match_db_[v].clear();
    match_frame_[v].clear();
    match_object_[v].clear();
  }
  const float ratio2 = static_cast<float>(params_.ratio_test * params_.ratio_test);
  for (int i = 0; i < rows; ++i) {
    const int row = knn_indices_.at<int>(i, 0);
    if (row < 0 || row >= static_cast<int>(target_->row_view.size()))
      continue;
    const auto v = static_cast<std::size_t>(target_->row_view[static_cast<std::size_t>(row)]);
    const auto f = static_cast<std::size_t>(target_->row_feature[static_cast<std::size_t>(row)]);
    // Lowe's ratio test against the nearest neighbour elsewhere on the object: the database
    // holds each spot at several scales, and those copies are not rivals. FLANN's L2 distances
    // are squared, hence the squared ratio.
    const float d0 = knn_dists_.at<float>(i, 0);
    float d1 = -1.0f;
    for (int j = 1; j < kKnn && d1 < 0.0f; ++j) {
      const int r = knn_indices_.at<int>(i, j);
      if (r < 0 || r >= static_cast<int>(target_->row_view.size()))
        continue;
      const auto vj = static_cast<std::size_t>(target_->row_view[static_cast<std::size_t>(r)]);
      const auto fj = static_cast<std::size_t>(target_->row_feature[static_cast<std::size_t>(r)]);
      if (!sameSpot(target_->views[vj], fj, target_->views[v], f))
        d1 = knn_dists_.at<float>(i, j);
    }
    if (d1 >= 0.0f && !(d0 < ratio2 * d1))
      continue;
    const ObjectView& from = target_->views[v];
    match_db_[v].push_back(from.keypoints_px[f]);
    match_frame_[v].push_back(keypoints_[static_cast<std::size_t>(i)].pt);
    if (from.hasObjectPoints())
      match_object_[v].push_back(from.points_object_m[f]);
  }
  int most_matches = 0;
  for (const auto& m : match_db_)
    most_matches = std::max(most_matches, static_cast<int>(m.size()));
  std::string best_why = "too few RANSAC inliers", upright_why;
  // With depth: the upright pose over all faces at once (upright_pose.h); the per-view
  // homographies and PnP below are the fallback, and the only way without depth.
  if (has_depth_ && params_.use_upright_pose) {
    if (searchUpright(frame)) {
      frames_since_verify_ = 0;
      return true;
    }
    upright_why = why_;
  }
  candidates_.clear();
  for (std::size_t v = 0; v < match_db_.size(); ++v) {
    const int n = static_cast<int>(match_db_[v].size());
    if (n < params_.min_matches)
      continue;
    const ObjectView& view = target_->views[v];
    if (view.hasObjectPoints()) {
      Candidate c;
      c.view = static_cast<int>(v);
      std::string why;
      if (solveCylinderPose(match_object_[v], match_frame_[v], frame.intrinsics, R_world_camera_,
                            params_.cylinder, cylinder_ws_, c.pose, why)) {
        c.inliers = c.pose.inliers;
        candidates_.push_back(c);
      } else {
        best_why = why;
      }
      continue;
    }
    const cv::Mat H = cv::findHomography(match_db_[v], match_frame_[v], cv::RANSAC,
                                         params_.ransac_px, inlier_mask_, 2000, 0.995);
    if (H.empty())
      continue;
    const int inliers = cv::countNonZero(inlier_mask_);
    if (inliers < params_.min_inliers)
      continue;
    const cv::Matx33d Hx(H);
    const std::string why =
        checkQuad(mapCorners(Hx, target_->views[v].imageCorners()), gray_.size(), params_);
    if (!why.empty()) {
      best_why = why;
      continue;
    }
    candidates_.push_back({static_cast<int>(v), inliers, Hx, CylinderPose{}});
  }
  std::sort(candidates_.begin(), candidates_.end(),
            [](const Candidate& a, const Candidate& b) { return a.inliers > b.inliers; });
  const std::size_t tries =
      std::min(candidates_.size(), static_cast<std::size_t>(std::max(1, params_.max_candidates)));
  for (std::size_t k = 0; k < tries; ++k) {
    H_ = candidates_[k].H;
    pose_ = candidates_[k].pose;
    view_ = candidates_[k].view;
    result_.inliers = candidates_[k].inliers;
    result_.tracking = false;
    if (finish(frame)) {
      frames_since_verify_ = 0;
      return true;
    }
    best_why = why_;
  }
  why_ = "'" + target_->name + "' not found: " + std::to_string(most_matches) +
         " ratio-test matches (" + (upright_why.empty() ? "" : upright_why + "; ") + best_why + ")";
  return false;
}

bool SurfaceObjectDetector::searchUpright(const RgbdFrame& frame) {
  const CameraIntrinsics& K = frame.intrinsics;
  upright_ws_.points.clear();
  int match = 0;
  for (std::size_t v = 0; v < match_db_.size(); ++v) {
    const ObjectView& view = target_->views[v];
    const std::optional<BoxFaceFrame> face = boxFaceFrame(view);
    if (!view.hasObjectPoints() && !(face && box_size_))
      continue;
    for (std::size_t k = 0; k < match_db_[v].size(); ++k, ++match) {
      const cv::Point2f px = match_frame_[v][k];
      const float z = depthNear(px);
      if (z <= 0.0f)
        continue;
      UprightCorrespondence c;
      c.p_measured = R_world_camera_ * (ray(K, px.x, px.y) * z);
      c.image_px = px;
      c.match = match;
      c.view = static_cast<int>(v);
      if (view.hasObjectPoints()) {
        const cv::Point3f& P = match_object_[v][k];
        c.p_model = Eigen::Vector3d(P.x, P.y, P.z);
        upright_ws_.points.push_back(c);
        continue;
      }
      c.p_model = boxFacePoint(view, *face, *box_size_, match_db_[v][k], false);
      upright_ws_.points.push_back(c);
      if (face->normal.z() == 0.0) {  // a vertical face: its pair's other member is visible too
        c.p_model = boxFacePoint(view, *face, *box_size_, match_db_[v][k], true);
        c.flipped = true;
        upright_ws_.points.push_back(c);
      }
    }
  }
  UprightPose pose;
  if (!solveUprightPose(params_.upright, upright_ws_, pose, why_))
    return false;
  const Eigen::Isometry3d T_camera_object = pose.T_camera_object(R_world_camera_);
  view_ = pose.view;
  const ObjectView& view = target_->views[static_cast<std::size_t>(view_)];
  result_.inliers = pose.inliers;
  result_.tracking = false;
  if (view.hasObjectPoints()) {
    pose_ = CylinderPose{};
    pose_.T_camera_object = T_camera_object;
    pose_.inliers = pose.inliers;
  } else {
    const BoxFaceFrame face = *boxFaceFrame(view);
    const double agree =
        boxFaceDepthAgreement(view, face, *box_size_, pose.flipped, T_camera_object, K, depth_,
                              params_.upright.depth_band_m);
    if (agree >= 0.0 && agree < params_.upright.min_depth_agree) {
      why_ = "upright pose: depth agrees with the posed " + view.face + " on " +
             std::to_string(static_cast<int>(100 * agree)) + " % of it";
      return false;
    }
    H_ = boxFaceHomography(view, face, *box_size_, pose.flipped, T_camera_object, K);
    if (const std::string bad =
            checkQuad(mapCorners(H_, view.imageCorners()), gray_.size(), params_);
        !bad.empty()) {
      why_ = "upright pose: " + bad;
      return false;
    }
  }
  return finish(frame);
}

float SurfaceObjectDetector::depthNear(const cv::Point2f& px) const {
  // The keypoint's pixel, else the nearest reading around it (a hole or an edge pixel).
  const int u0 = cvRound(px.x), v0 = cvRound(px.y);
  float best = 0.0f;
  for (int r = 0; r <= 1 && best <= 0.0f; ++r)
    for (int dv = -r; dv <= r; ++dv)
      for (int du = -r; du <= r; ++du) {
        const int u = u0 + du, v = v0 + dv;
        if (u < 0 || v < 0 || u >= depth_.cols || v >= depth_.rows)
          continue;
        const float z = depth_(v, u);
        if (z > 0.0f && (best <= 0.0f || z < best))
          best = z;
      }
  return best;
}

bool SurfaceObjectDetector::track() {
  if (track_prev_.size() < static_cast<std::size_t>(params_.min_track_inliers) ||
      pyramid_prev_.empty()) {
    why_ = "too few tracked points";
    return false;
  }
  const cv::Size win(params_.klt_window_px, params_.klt_window_px);
  cv::buildOpticalFlowPyramid(gray_, pyramid_cur_, win, params_.klt_levels);
  cv::calcOpticalFlowPyrLK(pyramid_prev_, pyramid_cur_, track_prev_, track_next_, track_status_,
                           track_err_, win, params_.klt_levels);
  ok_db_.clear();
  ok_next_.clear();
  const cv::Rect frame(0, 0, gray_.cols, gray_.rows);
  for (std::size_t i = 0; i < track_next_.size(); ++i) {
    if (track_status_[i] != 0 && frame.contains(track_next_[i])) {
      ok_db_.push_back(track_db_[i]);
      ok_next_.push_back(track_next_[i]);
    }
  }
  if (ok_db_.size() < static_cast<std::size_t>(params_.min_track_inliers)) {
    why_ = "tracking lost its points";
    return false;
  }
  const cv::Mat H =
      cv::findHomography(ok_db_, ok_next_, cv::RANSAC, params_.ransac_px, inlier_mask_, 500, 0.995);
  if (H.empty()) {
    why_ = "tracked points fit no homography";
    return false;
  }
  const int inliers = cv::countNonZero(inlier_mask_);
  const cv::Matx33d Hx(H);
  if (inliers < params_.min_track_inliers ||
      !checkQuad(mapCorners(Hx, target_->views[static_cast<std::size_t>(view_)].imageCorners()),
                 gray_.size(), params_)
           .empty()) {
    why_ = "tracked homography implausible";
    return false;
  }
  track_db_.clear();
  track_prev_.clear();
  for (std::size_t i = 0; i < ok_db_.size(); ++i) {
    if (inlier_mask_.at<unsigned char>(static_cast<int>(i)) != 0) {
      track_db_.push_back(ok_db_[i]);
      track_prev_.push_back(ok_next_[i]);
    }
  }
  reseed_ = inliers < params_.min_track_fraction * seeded_count_;
  H_ = Hx;
  result_.inliers = inliers;
  result_.tracking = true;
  return true;
}

void SurfaceObjectDetector::seedTracks() {
  // Corners to track, inside the object (its mask eroded so points do not sit on its border
  // and follow the background), mapped back into the database image by H⁻¹: exact for a plane.
  const cv::Rect box = cv::boundingRect(result_.mask) & cv::Rect(0, 0, gray_.cols, gray_.rows);
  track_db_.clear();
  track_prev_.clear();
  seeded_count_ = 0;
  if (box.width < 8 || box.height < 8)
    return;
  cv::erode(result_.mask(box), seed_mask_,
            cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
  cv::goodFeaturesToTrack(gray_(box), seeds_, params_.track_points, 0.01, 4.0, seed_mask_);
  const cv::Matx33d Hinv = H_.inv();
  const cv::Point2f offset(static_cast<float>(box.x), static_cast<float>(box.y));
  for (const cv::Point2f& s : seeds_) {
    track_prev_.push_back(s + offset);
    track_db_.push_back(apply(Hinv, s + offset));
  }
  seeded_count_ = static_cast<int>(track_prev_.size());
  reseed_ = false;
}

bool SurfaceObjectDetector::facePlane(const CameraIntrinsics& K, Eigen::Vector3d& n, double& d) {
  // Start: the homography's normal, the offset the median over the face's depth pixels (robust
  // to holes and to a hand over part of it). Then a least-squares refit on the depth points
  // within a band around that plane (which drops the table or a neighbouring face that the
  // outline's few pixels of error sample), twice, the band halved: the homography's normal of a
  // small or oblique face is loose, depth pins it.
  const cv::Rect box = cv::boundingRect(result_.mask);
  plane_offsets_.clear();
  plane_points_.clear();
  for (int v = box.y; v < box.br().y; v += 2) {
    const unsigned char* m = result_.mask.ptr<unsigned char>(v);
    const float* z = depth_.ptr<float>(v);
    for (int u = box.x; u < box.br().x; u += 2)
      if (m[u] != 0 && z[u] > 0.0f) {
        plane_points_.push_back(ray(K, u, v) * z[u]);
        plane_offsets_.push_back(n.dot(plane_points_.back()));
      }
  }
  if (plane_offsets_.size() < 8)
    return false;
  const auto mid = plane_offsets_.begin() + static_cast<long>(plane_offsets_.size() / 2);
  std::nth_element(plane_offsets_.begin(), mid, plane_offsets_.end());
  d = *mid;
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    int count = 0;
    const double band = pass == 0 ? params_.plane_fit_band_m : 0.5 * params_.plane_fit_band_m;
    for (const Eigen::Vector3d& p : plane_points_)
      if (std::abs(n.dot(p) - d) < band) {
        mean += p;
        ++count;
      }
    if (count < 30)
      return true;
    mean /= count;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : plane_points_)
      if (std::abs(n.dot(p) - d) < band)
        cov += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    // A face seen as a sliver (its second extent under ~1 cm) gives no normal: keep H's.
    if (eig.eigenvalues()(1) < 1e-5 * count)
      return true;
    Eigen::Vector3d fitted = eig.eigenvectors().col(0);
    if (fitted.dot(n) < 0.0)
      fitted = -fitted;
    if (fitted.dot(n) < std::cos(0.6))  // > 35° from H's: the fit caught something else
      return true;
    n = fitted;
    d = n.dot(mean);
  }
  return true;
}

bool SurfaceObjectDetector::lockedOnLabel() const {
  return target_ != nullptr && view_ >= 0 && view_ < static_cast<int>(target_->views.size()) &&
         target_->views[static_cast<std::size_t>(view_)].hasObjectPoints();
}

bool SurfaceObjectDetector::finishLabel(const RgbdFrame& frame, const ObjectView& view) {
  const CameraIntrinsics& K = frame.intrinsics;
  const CylinderShape shape{view.radius_m, view.height_m};
  result_.face = view.face;
  result_.packet.status = VisionStatus::ObjectOnSurface;
  // Depth must agree with the posed surface (rejects false poses) and pins its range.
  if (has_depth_ &&
      !checkCylinderOnDepth(depth_, K, shape, params_.cylinder, cylinder_ws_, pose_, why_)) {
    why_ = "'" + target_->name + "' " + why_;
    return false;
  }
  cylinderSilhouette(depth_, has_depth_, K, shape, pose_.T_camera_object, params_.occluder_margin_m,
                     result_.mask, result_.corners_px);
  // θz: the object's +x (the label's centre, s = 0.5) turned into the world, about world z.
  const Eigen::Vector3d x_world = R_world_camera_ * pose_.T_camera_object.linear().col(0);
  result_.theta_z_rad = std::atan2(x_world.y(), x_world.x());
  result_.p_camera_centre = pose_.T_camera_object.translation();
  result_.packet.p_camera_target = result_.p_camera_centre;
  result_.on_axis = true;
  result_.has_position = true;
  if (!has_depth_ || !pose_.depth_checked)
    result_.reason = "position from PnP on the label alone (no depth on it)";
  return true;
}

bool SurfaceObjectDetector::finish(const RgbdFrame& frame) {
  const ObjectView& view = target_->views[static_cast<std::size_t>(view_)];
  if (view.hasObjectPoints())
    return finishLabel(frame, view);
  const CameraIntrinsics& K = frame.intrinsics;
  result_.face = view.face;
  result_.on_axis = false;
  result_.corners_px = mapCorners(H_, view.imageCorners());
  const bool rectangular = view.outline_px.size() == 4;
  if (params_.refine_edges && rectangular)
    refineQuadEdges(gray_, result_.corners_px, params_, edge_ws_);

  // Mask: the outline (refined quad, or the taught outline through H).
  result_.mask.create(gray_.rows, gray_.cols);
  result_.mask.setTo(0);
  poly_.clear();
  if (rectangular) {
    for (const cv::Point2f& c : result_.corners_px)
      poly_.emplace_back(cvRound(c.x), cvRound(c.y));
  } else {
    for (const cv::Point2f& p : view.outline_px) {
      const cv::Point2f q = apply(H_, p);
      poly_.emplace_back(cvRound(q.x), cvRound(q.y));
    }
  }
  cv::fillPoly(result_.mask, std::vector<std::vector<cv::Point>>{poly_}, cv::Scalar(255));

  // θz: direction of the database image's x axis, turned into the world, about world z.
  Eigen::Vector3d r1, r2;
  planeAxes(H_, K, r1, r2);
  auto yawOf = [&](const Eigen::Vector3d& x_camera) {
    const Eigen::Vector3d x_world = R_world_camera_ * x_camera;
    return std::atan2(x_world.y(), x_world.x());
  };
  result_.theta_z_rad = yawOf(r1);

  const cv::Point2f c = apply(H_, view.centre_px);
  result_.has_position = false;
  result_.p_camera_centre.setZero();
  result_.packet.p_camera_target.setZero();
  result_.packet.status = VisionStatus::ObjectOnSurface;
  if (!has_depth_) {
    result_.reason = "no depth in the frame: 3D position unknown";
    return true;
  }
  Eigen::Vector3d n = r1.cross(r2).normalized();
  double d = 0.0;
  if (!facePlane(K, n, d)) {
    result_.reason = "no depth on the object: 3D position unknown";
    return true;
  }
  auto onPlane = [&](const cv::Point2f& px) {
    const Eigen::Vector3d r = ray(K, px.x, px.y);
    return Eigen::Vector3d(r * (d / n.dot(r)));
  };
  // The match must have the face's size at this depth (rejects false matches).
  if (view.hasMetricSize()) {
    std::array<Eigen::Vector3d, 4> P;
    for (std::size_t i = 0; i < 4; ++i)
      P[i] = onPlane(result_.corners_px[i]);
    const double w = 0.5 * ((P[1] - P[0]).norm() + (P[2] - P[3]).norm());
    const double h = 0.5 * ((P[3] - P[0]).norm() + (P[2] - P[1]).norm());
    auto misfit = [&](const ObjectView& v) {
      return std::max(std::abs(w / v.width_m - 1.0), std::abs(h / v.height_m - 1.0));
    };
    if (misfit(view) > params_.max_size_error) {
      why_ = "'" + target_->name + "' match is " + std::to_string(w * 1000).substr(0, 5) + " x " +
             std::to_string(h * 1000).substr(0, 5) + " mm at its depth, the object's " + view.face +
             " is " + std::to_string(view.width_m * 1000).substr(0, 5) + " x " +
             std::to_string(view.height_m * 1000).substr(0, 5) + " mm";
      return false;
    }
  }
  // Occluders (a hand above the object) are nearer than the plane: not part of the object.
  const cv::Rect box = cv::boundingRect(result_.mask);
  for (int v = box.y; v < box.br().y; ++v) {
    unsigned char* m = result_.mask.ptr<unsigned char>(v);
    const float* z = depth_.ptr<float>(v);
    for (int u = box.x; u < box.br().x; ++u) {
      if (m[u] == 0 || z[u] <= 0.0f)
        continue;
      const Eigen::Vector3d r = ray(K, u, v);
      if (z[u] < d / n.dot(r) - params_.occluder_margin_m)
        m[u] = 0;
    }
  }
  cv::morphologyEx(result_.mask(box), morph_tmp_, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  morph_tmp_.copyTo(result_.mask(box));
  // With the plane known, θz from the (edge-refined) top and bottom sides laid onto it: less
  // sensitive than the homography's perspective terms, which a few tracked points pin loosely.
  // A vertical face's x axis is horizontal, so its yaw is that of up × normal, and depth gives
  // the normal better than a small face's outline (whose sides are a few tens of pixels).
  if (rectangular) {
    Eigen::Vector3d x_axis = (onPlane(result_.corners_px[1]) - onPlane(result_.corners_px[0])) +
                             (onPlane(result_.corners_px[2]) - onPlane(result_.corners_px[3]));
    const Eigen::Vector3d up = R_world_camera_.transpose() * Eigen::Vector3d::UnitZ();
    if (std::abs(n.dot(up)) < std::sin(30.0 * std::numbers::pi / 180.0)) {
      const Eigen::Vector3d horizontal = up.cross(-n);  // −n: the face's outward normal
      x_axis = horizontal.dot(x_axis) >= 0.0 ? horizontal : Eigen::Vector3d(-horizontal);
    }
    result_.theta_z_rad = yawOf(x_axis);
  }
  result_.p_camera_centre = onPlane(c);
  if (view.radius_m > 0.0) {
    // A cylinder's label: the reported point is its axis, one radius behind the label's
    // centre along the horizontal part of the line of sight (the chord faces the camera).
    const Eigen::Vector3d up = R_world_camera_.transpose() * Eigen::Vector3d::UnitZ();
    Eigen::Vector3d sight = result_.p_camera_centre - result_.p_camera_centre.dot(up) * up;
    if (sight.norm() > 1e-6) {
      result_.p_camera_centre += view.radius_m * sight.normalized();
      result_.on_axis = true;
    }
  }
  result_.packet.p_camera_target = result_.p_camera_centre;
  result_.has_position = true;
  return true;
}

}  // namespace handover::vision
