#include "engine/vision/surface/upright_pose.h"

#include <algorithm>
#include <cmath>

namespace handover::vision {
namespace {

/// The pose mapping `m` onto `w` in the horizontal plane (2D Procrustes): the yaw from the
/// centred points' summed cross and dot products, the offset from the means (z included).
void fitYaw(const UprightPoseWorkspace& ws, const std::vector<char>& use, double& yaw,
            Eigen::Vector3d& p) {
  Eigen::Vector3d mean_m = Eigen::Vector3d::Zero(), mean_w = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t i = 0; i < ws.points.size(); ++i)
    if (use[i]) {
      mean_m += ws.points[i].p_model;
      mean_w += ws.points[i].p_measured;
      ++n;
    }
  mean_m /= n;
  mean_w /= n;
  double cross = 0.0, dot = 0.0;
  for (std::size_t i = 0; i < ws.points.size(); ++i)
    if (use[i]) {
      const Eigen::Vector3d a = ws.points[i].p_model - mean_m, b = ws.points[i].p_measured - mean_w;
      cross += a.x() * b.y() - a.y() * b.x();
      dot += a.x() * b.x() + a.y() * b.y();
    }
  yaw = std::atan2(cross, dot);
  p = mean_w - Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * mean_m;
}

/// Marks the correspondences that fit (yaw, p); returns how many matches fit (a match's two
/// model points count once).
int markFits(UprightPoseWorkspace& ws, double yaw, const Eigen::Vector3d& p, double tol,
             std::vector<char>& fits) {
  // The rotation about z written out: this runs for every hypothesis and correspondence.
  const double co = std::cos(yaw), si = std::sin(yaw), tol2 = tol * tol;
  int count = 0, last_match = -1;
  fits.assign(ws.points.size(), 0);
  for (std::size_t i = 0; i < ws.points.size(); ++i) {
    const UprightCorrespondence& c = ws.points[i];
    const Eigen::Vector3d& m = c.p_model;
    const double dz = m.z() + p.z() - c.p_measured.z();
    if (dz * dz >= tol2)
      continue;
    const double dx = co * m.x() - si * m.y() + p.x() - c.p_measured.x();
    const double dy = si * m.x() + co * m.y() + p.y() - c.p_measured.y();
    if (dx * dx + dy * dy + dz * dz < tol2 && c.match != last_match) {
      fits[i] = 1;
      last_match = c.match;  // twins are adjacent: the second of a fitting pair is not counted
      ++count;
    }
  }
  return count;
}

}  // namespace

Eigen::Isometry3d UprightPose::T_camera_object(const Eigen::Matrix3d& R_world_camera) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_world_camera.transpose() *
               Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = R_world_camera.transpose() * p_origin;
  return T;
}

std::optional<BoxFaceFrame> boxFaceFrame(const ObjectView& view) {
  if (view.radius_m != 0.0 || !view.hasMetricSize())
    return std::nullopt;
  // As handover-object-images renders them: the top (image up = object +x), the end turned
  // toward the robot (−x) and the side (−y), both with image up = +z.
  if (view.face == "top")
    return BoxFaceFrame{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()};
  if (view.face == "end")
    return BoxFaceFrame{-Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()};
  if (view.face == "side")
    return BoxFaceFrame{-Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  return std::nullopt;
}

std::optional<Eigen::Vector3d> boxSizeOf(const ObjectEntry& entry) {
  const ObjectView *end = nullptr, *side = nullptr;
  for (const ObjectView& v : entry.views) {
    if (!boxFaceFrame(v))
      continue;
    if (v.face == "end")
      end = &v;
    else if (v.face == "side")
      side = &v;
  }
  if (end == nullptr || side == nullptr)
    return std::nullopt;
  // end: across = y, up = z; side: across = x, up = z.
  return Eigen::Vector3d(side->width_m, end->width_m, end->height_m);
}

Eigen::Vector3d boxFacePoint(const ObjectView& view, const BoxFaceFrame& frame,
                             const Eigen::Vector3d& box_size, const cv::Point2f& px, bool flipped) {
  const Eigen::Vector3d right = frame.up.cross(frame.normal);
  const double s = px.x / view.image_size.width - 0.5, t = 0.5 - px.y / view.image_size.height;
  Eigen::Vector3d p = frame.normal.cwiseProduct(0.5 * box_size) + s * view.width_m * right +
                      t * view.height_m * frame.up;
  if (flipped)  // the pair's other face: the same print on the box turned half a turn
    p = Eigen::Vector3d(-p.x(), -p.y(), p.z());
  return p;
}

cv::Matx33d boxFaceHomography(const ObjectView& view, const BoxFaceFrame& frame,
                              const Eigen::Vector3d& box_size, bool flipped,
                              const Eigen::Isometry3d& T_camera_object, const CameraIntrinsics& K) {
  // Model point = a·u + b·v + c (affine in the database pixel), so camera point = R(a u + b v +
  // c) + t and H = K [Ra, Rb, Rc + t].
  const Eigen::Vector3d c = boxFacePoint(view, frame, box_size, {0.0f, 0.0f}, flipped);
  const Eigen::Vector3d a = boxFacePoint(view, frame, box_size, {1.0f, 0.0f}, flipped) - c;
  const Eigen::Vector3d b = boxFacePoint(view, frame, box_size, {0.0f, 1.0f}, flipped) - c;
  const Eigen::Matrix3d& R = T_camera_object.linear();
  Eigen::Matrix3d M;
  M.col(0) = R * a;
  M.col(1) = R * b;
  M.col(2) = R * c + T_camera_object.translation();
  Eigen::Matrix3d Km;
  Km << K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1;
  const Eigen::Matrix3d H = Km * M;
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col)
      out(r, col) = H(r, col) / H(2, 2);
  return out;
}

double boxFaceDepthAgreement(const ObjectView& view, const BoxFaceFrame& frame,
                             const Eigen::Vector3d& box_size, bool flipped,
                             const Eigen::Isometry3d& T_camera_object, const CameraIntrinsics& K,
                             const cv::Mat1f& depth_m, double band_m) {
  constexpr int kGrid = 12;
  int agree = 0, known = 0;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      // Cell centres, inset from the edges (whose pixels mix the face with what is behind).
      const cv::Point2f px(
          static_cast<float>((0.1 + 0.8 * (i + 0.5) / kGrid) * view.image_size.width),
          static_cast<float>((0.1 + 0.8 * (j + 0.5) / kGrid) * view.image_size.height));
      const Eigen::Vector3d p = T_camera_object * boxFacePoint(view, frame, box_size, px, flipped);
      if (p.z() <= 0.0)
        continue;
      const Eigen::Vector2d uv = K.project(p);
      const int u = static_cast<int>(std::lround(uv.x())),
                v = static_cast<int>(std::lround(uv.y()));
      if (u < 0 || v < 0 || u >= depth_m.cols || v >= depth_m.rows)
        continue;
      const float z = depth_m(v, u);
      if (z <= 0.0f || z < p.z() - band_m)  // no reading, or something in front
        continue;
      ++known;
      agree += std::abs(z - p.z()) < band_m;
    }
  return known < 8 ? -1.0 : static_cast<double>(agree) / known;
}

bool solveUprightPose(const UprightPoseParams& params, UprightPoseWorkspace& ws, UprightPose& pose,
                      std::string& why) {
  const std::size_t n = ws.points.size();
  if (n < 2) {
    why = "too few matches with depth for an upright pose";
    return false;
  }
  // Every pair is a hypothesis (deterministic, and cheap next to SIFT: a few thousand pairs).
  // A pair must be rigid (the same distance on the model and in depth, the same rise) and
  // span enough of the model to fix the yaw.
  const double tol = params.inlier_m;
  int best = 0;
  double best_yaw = 0.0;
  Eigen::Vector3d best_p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const UprightCorrespondence& a = ws.points[i];
    for (std::size_t j = i + 1; j < n; ++j) {
      const UprightCorrespondence& b = ws.points[j];
      if (a.match == b.match)
        continue;
      const Eigen::Vector3d dm = b.p_model - a.p_model, dw = b.p_measured - a.p_measured;
      const double span = dm.head<2>().norm();
      if (span < params.min_pair_m || std::abs(dm.z() - dw.z()) > tol ||
          std::abs(span - dw.head<2>().norm()) > tol)
        continue;
      const double yaw = std::atan2(dw.y(), dw.x()) - std::atan2(dm.y(), dm.x());
      const Eigen::Vector3d p =
          0.5 * (a.p_measured + b.p_measured) -
          Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * (0.5 * (a.p_model + b.p_model));
      const int count = markFits(ws, yaw, p, tol, ws.fits);
      if (count > best) {
        best = count;
        best_yaw = yaw;
        best_p = p;
      }
    }
  }
  if (best < params.min_inliers) {
    why = "upright pose: " + std::to_string(best) + " consistent matches (needs " +
          std::to_string(params.min_inliers) + ")";
    return false;
  }
  // Refit on the inliers, twice (the refit may take in a few more).
  double yaw = best_yaw;
  Eigen::Vector3d p = best_p;
  for (int pass = 0; pass < 2; ++pass) {
    markFits(ws, yaw, p, tol, ws.best_fits);
    fitYaw(ws, ws.best_fits, yaw, p);
  }
  markFits(ws, yaw, p, tol, ws.best_fits);
  // Distinct image points (SIFT gives one spot several keypoints at different orientations:
  // they are one observation), the residual, and the face most inliers are on.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  ws.distinct.clear();
  double sq = 0.0;
  int fitted = 0;
  auto& per_face = ws.per_face;
  per_face.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (!ws.best_fits[i])
      continue;
    const UprightCorrespondence& c = ws.points[i];
    sq += (R * c.p_model + p - c.p_measured).squaredNorm();
    ++fitted;
    const int key = 2 * c.view + (c.flipped ? 1 : 0);
    auto it = std::find_if(per_face.begin(), per_face.end(),
                           [&](const auto& f) { return f.first == key; });
    if (it == per_face.end())
      per_face.emplace_back(key, 1);
    else
      ++it->second;
    if (std::none_of(ws.distinct.begin(), ws.distinct.end(), [&](const cv::Point2f& q) {
          return std::abs(q.x - c.image_px.x) < 1.5f && std::abs(q.y - c.image_px.y) < 1.5f;
        }))
      ws.distinct.push_back(c.image_px);
  }
  const int distinct = static_cast<int>(ws.distinct.size());
  if (distinct < params.min_inliers) {
    why = "upright pose: " + std::to_string(distinct) + " distinct consistent matches (needs " +
          std::to_string(params.min_inliers) + ")";
    return false;
  }
  const auto top =
      std::max_element(per_face.begin(), per_face.end(),
                       [](const auto& l, const auto& r) { return l.second < r.second; });
  pose.yaw_rad = yaw;
  pose.p_origin = p;
  pose.inliers = distinct;
  pose.view = top->first / 2;
  pose.flipped = (top->first % 2) != 0;
  pose.rms_m = std::sqrt(sq / std::max(1, fitted));
  return true;
}

}  // namespace handover::vision
