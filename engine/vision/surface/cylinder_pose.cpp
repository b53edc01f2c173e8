#include "engine/vision/surface/cylinder_pose.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>

namespace handover::vision {
namespace {

cv::Matx33d cameraMatrix(const CameraIntrinsics& K) {
  return {K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1};
}

Eigen::Isometry3d poseOf(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      T.linear()(r, c) = R(r, c);
    T.translation()(r) = tvec.at<double>(r);
  }
  return T;
}

/// Smallest λ > 0 with o + λ d on the cylinder (side or caps), 0 when none; the ray's camera
/// z is 1 per unit λ (d = R · (x, y, 1)), so λ is the depth.
double hitDepth(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double hz) {
  double best = 0.0;
  auto take = [&](double lambda) {
    if (lambda > 0.0 && (best == 0.0 || lambda < best))
      best = lambda;
  };
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-12) {
    const double b = 2.0 * (o.x() * d.x() + o.y() * d.y());
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double lambda = (-b - std::sqrt(disc)) / (2.0 * a);  // the near side
      if (std::abs(o.z() + lambda * d.z()) <= hz)
        take(lambda);
    }
  }
  if (std::abs(d.z()) > 1e-12)
    for (const double zc : {hz, -hz}) {
      const double lambda = (zc - o.z()) / d.z();
      const double x = o.x() + lambda * d.x(), y = o.y() + lambda * d.y();
      if (x * x + y * y <= r * r)
        take(lambda);
    }
  return best;
}

}  // namespace

bool solveCylinderPose(const std::vector<cv::Point3f>& points_object,
                       const std::vector<cv::Point2f>& points_image, const CameraIntrinsics& K,
                       const Eigen::Matrix3d& R_world_camera, const CylinderPoseParams& params,
                       CylinderPoseWorkspace& ws, CylinderPose& pose, std::string& why) {
  const int n = static_cast<int>(points_object.size());
  if (n < std::max(6, params.min_inliers) || points_image.size() != points_object.size()) {
    why = "only " + std::to_string(n) + " label matches for PnP";
    return false;
  }
  const cv::Matx33d Kc = cameraMatrix(K);
  const bool solved =
      cv::solvePnPRansac(points_object, points_image, Kc, cv::noArray(), ws.rvec, ws.tvec, false,
                         params.ransac_iterations, static_cast<float>(params.ransac_px), 0.995,
                         ws.inliers, cv::SOLVEPNP_AP3P);
  if (!solved || ws.inliers.rows < params.min_inliers) {
    why = "PnP: " + std::to_string(ws.inliers.rows) + " inliers of " + std::to_string(n) +
          " (needs " + std::to_string(params.min_inliers) + ")";
    return false;
  }
  ws.in_object.clear();
  ws.in_image.clear();
  for (int i = 0; i < ws.inliers.rows; ++i) {
    const int k = ws.inliers.at<int>(i);
    ws.in_object.push_back(points_object[static_cast<std::size_t>(k)]);
    ws.in_image.push_back(points_image[static_cast<std::size_t>(k)]);
  }
  cv::solvePnPRefineLM(ws.in_object, ws.in_image, Kc, cv::noArray(), ws.rvec, ws.tvec);
  // Iterate once more on the refined pose's inliers: EPnP's minimal samples are loose.
  cv::projectPoints(points_object, ws.rvec, ws.tvec, Kc, cv::noArray(), ws.projected);
  ws.in_object.clear();
  ws.in_image.clear();
  for (int k = 0; k < n; ++k)
    if (cv::norm(ws.projected[static_cast<std::size_t>(k)] -
                 points_image[static_cast<std::size_t>(k)]) < params.ransac_px) {
      ws.in_object.push_back(points_object[static_cast<std::size_t>(k)]);
      ws.in_image.push_back(points_image[static_cast<std::size_t>(k)]);
    }
  const int inliers = static_cast<int>(ws.in_object.size());
  if (inliers < params.min_inliers) {
    why = "PnP: " + std::to_string(inliers) + " inliers after refinement";
    return false;
  }
  cv::solvePnPRefineLM(ws.in_object, ws.in_image, Kc, cv::noArray(), ws.rvec, ws.tvec);
  cv::projectPoints(ws.in_object, ws.rvec, ws.tvec, Kc, cv::noArray(), ws.projected);
  double sq = 0.0;
  for (int k = 0; k < inliers; ++k) {
    const cv::Point2f e =
        ws.projected[static_cast<std::size_t>(k)] - ws.in_image[static_cast<std::size_t>(k)];
    sq += e.dot(e);
  }
  const double rms = std::sqrt(sq / inliers);
  if (rms > params.max_rms_px) {
    why = "PnP reprojection " + std::to_string(rms).substr(0, 4) + " px RMS";
    return false;
  }
  const Eigen::Isometry3d T = poseOf(ws.rvec, ws.tvec);
  if (T.translation().z() <= 0.0) {
    why = "PnP pose behind the camera";
    return false;
  }
  // Objects stand on the table (000 §3A): the axis is vertical.
  const Eigen::Vector3d axis_world = R_world_camera * T.linear().col(2);
  if (axis_world.z() < std::cos(params.max_axis_tilt_rad)) {
    why =
        "PnP pose tilted " +
        std::to_string(std::acos(std::clamp(axis_world.z(), -1.0, 1.0)) * 180.0 / std::numbers::pi)
            .substr(0, 5) +
        "° from upright";
    return false;
  }
  // The matched points must lie on the half of the side the camera sees (a mirrored pose
  // puts them on the far side).
  const Eigen::Vector3d eye_object = T.inverse().translation();
  int facing = 0;
  for (const cv::Point3f& p : ws.in_object) {
    const Eigen::Vector2d normal(p.x, p.y);
    facing += normal.dot(Eigen::Vector2d(eye_object.x() - p.x, eye_object.y() - p.y)) > 0.0;
  }
  if (facing < params.min_facing_fraction * inliers) {
    why = "PnP pose shows its matches on the far side";
    return false;
  }
  pose.T_camera_object = T;
  pose.inliers = inliers;
  pose.rms_px = rms;
  pose.depth_checked = false;
  pose.depth_offset_m = 0.0;
  return true;
}

double cylinderDepthAt(const Eigen::Isometry3d& T_object_camera, const CylinderShape& shape,
                       const CameraIntrinsics& K, double u, double v) {
  const Eigen::Vector3d ray((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
  return hitDepth(T_object_camera.translation(), T_object_camera.linear() * ray, shape.radius_m,
                  0.5 * shape.height_m);
}

cv::Rect cylinderImageBox(const Eigen::Isometry3d& T_camera_object, const CylinderShape& shape,
                          const CameraIntrinsics& K) {
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
  const double r = shape.radius_m, hz = 0.5 * shape.height_m;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p =
        T_camera_object * Eigen::Vector3d(i & 1 ? r : -r, i & 2 ? r : -r, i & 4 ? hz : -hz);
    if (p.z() < 0.05)
      return {};
    const double u = K.fx * p.x() / p.z() + K.cx, v = K.fy * p.y() / p.z() + K.cy;
    u0 = std::min(u0, u);
    v0 = std::min(v0, v);
    u1 = std::max(u1, u);
    v1 = std::max(v1, v);
  }
  const cv::Rect box(
      cv::Point(static_cast<int>(std::floor(u0)), static_cast<int>(std::floor(v0))),
      cv::Point(static_cast<int>(std::ceil(u1)) + 1, static_cast<int>(std::ceil(v1)) + 1));
  return box & cv::Rect(0, 0, K.width, K.height);
}

bool checkCylinderOnDepth(const cv::Mat1f& depth_m, const CameraIntrinsics& K,
                          const CylinderShape& shape, const CylinderPoseParams& params,
                          CylinderPoseWorkspace& ws, CylinderPose& pose, std::string& why) {
  const Eigen::Isometry3d T_oc = pose.T_camera_object.inverse();
  const cv::Rect box = cylinderImageBox(pose.T_camera_object, shape, K);
  ws.offsets.clear();
  ws.ratios.clear();
  const int step = std::max(1, params.depth_step_px);
  for (int v = box.y; v < box.br().y; v += step) {
    const float* z = depth_m.ptr<float>(v);
    for (int u = box.x; u < box.br().x; u += step) {
      if (z[u] <= 0.0f)
        continue;
      const double model = cylinderDepthAt(T_oc, shape, K, u, v);
      if (model <= 0.0)
        continue;
      ws.offsets.push_back(static_cast<float>(z[u] - model));
      ws.ratios.push_back(static_cast<float>(z[u] / model));
    }
  }
  const int total = static_cast<int>(ws.offsets.size());
  if (total < params.min_depth_pixels)
    return true;  // too little depth to judge: PnP's range stands
  // The median offset of the pixels not occluded (an occluder is nearer than the surface).
  std::vector<float>& off = ws.offsets;
  std::vector<float>& sorted = ws.sorted;
  sorted.assign(off.begin(), off.end());
  const auto mid = sorted.begin() + static_cast<long>(sorted.size() / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  const double median = *mid;
  int agree = 0;
  double ratio_sum = 0.0;
  for (int i = 0; i < total; ++i)
    if (std::abs(off[static_cast<std::size_t>(i)] - median) < params.depth_band_m) {
      ++agree;
      ratio_sum += ws.ratios[static_cast<std::size_t>(i)];
    }
  if (std::abs(median) > params.max_depth_offset_m || agree < params.min_depth_agree * total) {
    why = "label pose disagrees with depth: median offset " +
          std::to_string(median * 1000).substr(0, 5) + " mm, " + std::to_string(agree) + " of " +
          std::to_string(total) + " pixels agree";
    return false;
  }
  // Scaling the pose about the camera keeps its projection and moves it onto the depth.
  pose.T_camera_object.translation() *= ratio_sum / agree;
  pose.depth_offset_m = median;
  pose.depth_checked = true;
  return true;
}

void cylinderSilhouette(const cv::Mat1f& depth_m, bool has_depth, const CameraIntrinsics& K,
                        const CylinderShape& shape, const Eigen::Isometry3d& T_camera_object,
                        double occluder_margin_m, cv::Mat1b& mask,
                        std::array<cv::Point2f, 4>& corners) {
  mask.create(K.height, K.width);
  mask.setTo(0);
  const Eigen::Isometry3d T_oc = T_camera_object.inverse();
  const cv::Rect box = cylinderImageBox(T_camera_object, shape, K);
  for (int v = box.y; v < box.br().y; ++v) {
    unsigned char* m = mask.ptr<unsigned char>(v);
    const float* z = has_depth ? depth_m.ptr<float>(v) : nullptr;
    for (int u = box.x; u < box.br().x; ++u) {
      const double model = cylinderDepthAt(T_oc, shape, K, u, v);
      if (model <= 0.0)
        continue;
      if (z != nullptr && z[u] > 0.0f && z[u] < model - occluder_margin_m)
        continue;  // something nearer: an occluder (a hand)
      m[u] = 255;
    }
  }
  // The side's outline box: rim points at ±r across the line of sight (right = up × toward the
  // eye, as seen from outside), top and bottom.
  const Eigen::Vector3d eye = T_oc.translation();
  Eigen::Vector3d toward(eye.x(), eye.y(), 0.0);
  if (toward.norm() < 1e-9)
    toward = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d right = Eigen::Vector3d::UnitZ().cross(toward.normalized());
  const double r = shape.radius_m, hz = 0.5 * shape.height_m;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d rim[4] = {-r * right + hz * up, r * right + hz * up, r * right - hz * up,
                                  -r * right - hz * up};
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d p = T_camera_object * rim[i];
    corners[i] = {static_cast<float>(K.fx * p.x() / p.z() + K.cx),
                  static_cast<float>(K.fy * p.y() / p.z() + K.cy)};
  }
}

}  // namespace handover::vision
