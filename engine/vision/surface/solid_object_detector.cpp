#include "engine/vision/surface/solid_object_detector.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace handover::vision {
namespace {

/// Sum-normalised ratio of a colour to the table's (B, G, R): the light's colour and level
/// cancel (both are lit alike); zero when either is black.
cv::Vec3f chromaOf(const cv::Vec3f& bgr, const cv::Vec3f& table_bgr) {
  cv::Vec3f r;
  for (int c = 0; c < 3; ++c)
    r[c] = bgr[c] / std::max(table_bgr[c], 0.5f);
  const float sum = r[0] + r[1] + r[2];
  return sum > 0.0f ? r / sum : cv::Vec3f(0, 0, 0);
}

/// The fraction of its bounding rectangle an upright solid's footprint fills.
double expectedFill(bool cylinder) {
  return cylinder ? std::numbers::pi / 4.0 : 1.0;
}

/// Connected regions of `above` (4-neighbours) whose neighbouring pixels' depths differ by less
/// than `max_step_m`: an object's faces are smooth in depth, while the edge where a near object
/// overlaps one behind it in the image is a jump of decimetres (plain 8-connectivity merged a
/// 20 cm bottle with the block behind it). Labels from 1; returns the count (labels + 1), with
/// each region's box and pixel count in `stats` (OpenCV's CC_STAT_* layout).
int smoothRegions(const cv::Mat1b& above, const cv::Mat1f& depth_m, float max_step_m,
                  cv::Mat& labels, cv::Mat& stats, std::vector<cv::Point>& stack) {
  labels.create(above.size(), CV_32S);
  labels.setTo(0);
  std::vector<cv::Vec<int, 5>> st(1, cv::Vec<int, 5>(0, 0, 0, 0, 0));
  int next = 1;
  for (int v0 = 0; v0 < above.rows; ++v0)
    for (int u0 = 0; u0 < above.cols; ++u0) {
      if (above(v0, u0) == 0 || labels.at<int>(v0, u0) != 0)
        continue;
      const int l = next++;
      int x0 = u0, y0 = v0, x1 = u0, y1 = v0, n = 0;
      stack.assign(1, {u0, v0});
      labels.at<int>(v0, u0) = l;
      while (!stack.empty()) {
        const cv::Point p = stack.back();
        stack.pop_back();
        ++n;
        x0 = std::min(x0, p.x);
        x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y);
        y1 = std::max(y1, p.y);
        const float z = depth_m(p);
        const cv::Point nb[4] = {{p.x - 1, p.y}, {p.x + 1, p.y}, {p.x, p.y - 1}, {p.x, p.y + 1}};
        for (const cv::Point& q : nb) {
          if (q.x < 0 || q.y < 0 || q.x >= above.cols || q.y >= above.rows)
            continue;
          if (above(q) == 0 || labels.at<int>(q) != 0 || std::abs(depth_m(q) - z) >= max_step_m)
            continue;
          labels.at<int>(q) = l;
          stack.push_back(q);
        }
      }
      st.emplace_back(x0, y0, x1 - x0 + 1, y1 - y0 + 1, n);
    }
  stats.create(static_cast<int>(st.size()), 5, CV_32S);
  for (std::size_t i = 0; i < st.size(); ++i)
    for (int c = 0; c < 5; ++c)
      stats.at<int>(static_cast<int>(i), c) = st[i][c];
  return next;
}

}  // namespace

std::optional<SolidTarget> solidTargetOf(const ObjectEntry& entry, const ObjectDatabase& db) {
  if (!entry.solid)
    return std::nullopt;
  const ObjectSolid& s = *entry.solid;
  SolidTarget t;
  t.long_side_m = std::max(s.size_m.x(), s.size_m.y());
  t.short_side_m = std::min(s.size_m.x(), s.size_m.y());
  t.height_m = s.size_m.z();
  t.cylinder = s.cylinder;
  if (s.hasColour() && db.referenceSurfaceBgr())
    t.chroma = chromaOf(s.median_bgr, *db.referenceSurfaceBgr());
  return t;
}

void detectSolid(const RgbdFrame& frame, const cv::Mat1f& depth_m, const SolidTarget& target,
                 const SolidParams& params, SolidWorkspace& ws, SurfaceDetection& out) {
  ws.regions.clear();
  out.solid.reset();
  out.has_position = false;
  out.face = "solid";
  out.on_axis = false;
  out.inliers = 0;
  auto fail = [&](const std::string& why) {
    out.packet.status = VisionStatus::Lost;
    out.packet.p_camera_target.setZero();
    out.p_camera_centre.setZero();
    out.reason = why;
  };
  std::vector<cv::Rect> unused;
  findCandidateRegions(depth_m, frame.intrinsics, params.plane, ws.plane, unused);
  if (!ws.plane.has_plane) {
    fail("no table in view (no dominant plane in depth)");
    return;
  }
  const Eigen::Vector3d n = ws.plane.plane_n.cast<double>();  // away from the camera
  const double d = ws.plane.plane_d;
  const Eigen::Matrix3d R_world_camera = frame.T_world_camera.linear();
  const Eigen::Vector3d up_camera = -n;
  if ((R_world_camera * up_camera).z() < std::cos(params.max_plane_tilt_rad)) {
    fail("the dominant plane in view is not level: not a table");
    return;
  }
  // The plane's axes: e1 along the world's x laid onto it, e2 = up × e1.
  Eigen::Vector3d e1 = R_world_camera.transpose() * Eigen::Vector3d::UnitX();
  e1 = (e1 - e1.dot(up_camera) * up_camera).normalized();
  const Eigen::Vector3d e2 = up_camera.cross(e1);

  // Heights above the plane, per pixel.
  const CameraIntrinsics& K = frame.intrinsics;
  const int rows = depth_m.rows, cols = depth_m.cols;
  ws.height.create(rows, cols);
  ws.above.create(rows, cols);
  ws.on_plane.create(rows, cols);
  const auto plane_band = static_cast<float>(0.6 * params.min_height_m);
  for (int v = 0; v < rows; ++v) {
    const float* z = depth_m.ptr<float>(v);
    float* h = ws.height.ptr<float>(v);
    unsigned char* a = ws.above.ptr<unsigned char>(v);
    unsigned char* o = ws.on_plane.ptr<unsigned char>(v);
    const double y = (v - K.cy) / K.fy;
    for (int u = 0; u < cols; ++u) {
      if (!(z[u] > 0.0f)) {
        h[u] = std::numeric_limits<float>::quiet_NaN();
        a[u] = o[u] = 0;
        continue;
      }
      const double x = (u - K.cx) / K.fx;
      const double hh = d - z[u] * (n.x() * x + n.y() * y + n.z());
      h[u] = static_cast<float>(hh);
      a[u] = hh > params.min_height_m && hh < params.max_height_m ? 255 : 0;
      o[u] = std::abs(hh) < plane_band ? 255 : 0;
    }
  }
  const int count = smoothRegions(ws.above, depth_m, static_cast<float>(params.max_depth_step_m),
                                  ws.labels, ws.stats, ws.stack);

  int best = -1;
  std::vector<cv::Point2f> best_footprint;
  cv::RotatedRect best_rect;
  for (int l = 1; l < count; ++l) {
    if (ws.stats.at<int>(l, cv::CC_STAT_AREA) < params.min_region_px)
      continue;
    SolidRegion r;
    r.box_px =
        cv::Rect(ws.stats.at<int>(l, cv::CC_STAT_LEFT), ws.stats.at<int>(l, cv::CC_STAT_TOP),
                 ws.stats.at<int>(l, cv::CC_STAT_WIDTH), ws.stats.at<int>(l, cv::CC_STAT_HEIGHT));
    r.pixels = ws.stats.at<int>(l, cv::CC_STAT_AREA);
    // Heights and the footprint: every point dropped onto the plane, in plane coordinates (mm
    // would do for minAreaRect; metres as floats keep it simple).
    ws.heights.clear();
    ws.footprint.clear();
    ws.region.create(r.box_px.size());
    for (int v = r.box_px.y; v < r.box_px.br().y; ++v) {
      const int* lab = ws.labels.ptr<int>(v);
      const float* z = depth_m.ptr<float>(v);
      const float* h = ws.height.ptr<float>(v);
      unsigned char* m = ws.region.ptr<unsigned char>(v - r.box_px.y);
      const double y = (v - K.cy) / K.fy;
      for (int u = r.box_px.x; u < r.box_px.br().x; ++u) {
        const bool in = lab[u] == l;
        m[u - r.box_px.x] = in ? 255 : 0;
        if (!in)
          continue;
        const Eigen::Vector3d p(z[u] * (u - K.cx) / K.fx, z[u] * y, z[u]);
        const Eigen::Vector3d q = p - h[u] * up_camera;
        ws.heights.push_back(h[u]);
        ws.footprint.emplace_back(static_cast<float>(q.dot(e1)), static_cast<float>(q.dot(e2)));
      }
    }
    const auto pct = [&](double f) {
      const auto k = static_cast<long>(std::clamp(f, 0.0, 1.0) * (ws.heights.size() - 1));
      std::nth_element(ws.heights.begin(), ws.heights.begin() + k, ws.heights.end());
      return static_cast<double>(ws.heights[static_cast<std::size_t>(k)]);
    };
    r.top_m = pct(params.top_percentile);
    r.low_m = pct(0.02);
    r.stands = r.low_m <= params.stands_within_m;
    const cv::RotatedRect rect = cv::minAreaRect(ws.footprint);
    r.long_side_m = std::max(rect.size.width, rect.size.height);
    r.short_side_m = std::min(rect.size.width, rect.size.height);
    cv::convexHull(ws.footprint, ws.hull);
    const double rect_area = static_cast<double>(rect.size.width) * rect.size.height;
    r.fill = rect_area > 0.0 ? cv::contourArea(ws.hull) / rect_area : 0.0;

    // Colour against the table next to it.
    cv::Mat1b inner;
    cv::erode(ws.region, inner, cv::Mat(), cv::Point(-1, -1), 2);
    const cv::Vec3f obj =
        medianBgr(frame.bgr(r.box_px), cv::countNonZero(inner) > 30 ? inner : ws.region);
    cv::Rect ring_box(r.box_px.x - params.surface_ring_px, r.box_px.y - params.surface_ring_px,
                      r.box_px.width + 2 * params.surface_ring_px,
                      r.box_px.height + 2 * params.surface_ring_px);
    ring_box &= cv::Rect(0, 0, cols, rows);
    const cv::Vec3f table = medianBgr(frame.bgr(ring_box), ws.on_plane(ring_box));
    r.table_level = (table[0] + table[1] + table[2]) / 3.0;
    if (r.table_level > 0.0)
      r.chroma = chromaOf(obj, table);

    // The fit.
    const double dh = (r.top_m - target.height_m) / params.height_tol_m;
    const double dl = (r.long_side_m - target.long_side_m) / params.footprint_tol_m;
    const double ds = (r.short_side_m - target.short_side_m) / params.footprint_tol_m;
    const double df = (r.fill - expectedFill(target.cylinder)) / params.fill_tol;
    double dc = 0.0;
    if (target.chroma != cv::Vec3f(0, 0, 0) && r.table_level > 0.0) {
      bool clipped = false;
      for (int c = 0; c < 3; ++c)
        clipped = clipped || obj[c] >= 250.0f || table[c] >= 250.0f;
      const double object_sum = std::max(1.0f, obj[0] + obj[1] + obj[2]);
      r.colour_tol = params.chroma_tol + params.chroma_noise_levels / object_sum +
                     (clipped ? params.chroma_clipped_extra : 0.0);
      r.colour_off = cv::norm(r.chroma - target.chroma);
      dc = r.colour_off / r.colour_tol;
    }
    char why[160];
    if (!r.stands) {
      std::snprintf(why, sizeof why, "does not stand on the table (lowest %.3f m above it)",
                    r.low_m);
    } else if (std::abs(dh) > 1.0) {
      std::snprintf(why, sizeof why, "%.3f m tall, not %.3f", r.top_m, target.height_m);
    } else if (std::abs(dl) > 1.0 || std::abs(ds) > 1.0) {
      std::snprintf(why, sizeof why, "%.3f × %.3f m, not %.3f × %.3f", r.long_side_m,
                    r.short_side_m, target.long_side_m, target.short_side_m);
    } else if (std::abs(df) > 1.0) {
      std::snprintf(why, sizeof why, "fills %.2f of its footprint, not %.2f (%s)", r.fill,
                    expectedFill(target.cylinder), target.cylinder ? "a cylinder" : "a box");
    } else if (dc > 1.0) {
      std::snprintf(why, sizeof why, "colour %.3f off", cv::norm(r.chroma - target.chroma));
    } else {
      why[0] = '\0';
      r.cost = dh * dh + dl * dl + ds * ds + df * df + dc * dc;
    }
    r.why = why;
    ws.regions.push_back(r);
    if (r.cost >= 0.0 && (best < 0 || r.cost < ws.regions[static_cast<std::size_t>(best)].cost)) {
      best = static_cast<int>(ws.regions.size()) - 1;
      best_rect = rect;
      out.mask.create(rows, cols);
      cv::compare(ws.labels, l, out.mask, cv::CMP_EQ);
    }
  }
  if (best < 0) {
    std::string why = "no region on the table fits the object";
    for (const SolidRegion& r : ws.regions)
      if (r.stands)
        why += "; (" + std::to_string(r.box_px.x + r.box_px.width / 2) + "," +
               std::to_string(r.box_px.y + r.box_px.height / 2) + ") " + r.why;
    fail(why);
    return;
  }
  const SolidRegion& r = ws.regions[static_cast<std::size_t>(best)];
  const Eigen::Vector3d q_centre = d * n + best_rect.center.x * e1 + best_rect.center.y * e2;
  // The plane's point nearest the origin is d·n (|n| = 1); the footprint's centre in the plane.
  SurfaceDetection::Solid s;
  s.p_camera_top_centre = q_centre + r.top_m * up_camera;
  s.up_camera = up_camera;
  const double a = best_rect.angle * std::numbers::pi / 180.0;
  Eigen::Vector3d axis = std::cos(a) * e1 + std::sin(a) * e2;  // along rect.size.width
  if (best_rect.size.width < best_rect.size.height)
    axis = up_camera.cross(axis);
  s.long_axis_camera = axis.normalized();
  s.long_side_m = r.long_side_m;
  s.short_side_m = r.short_side_m;
  s.height_m = r.top_m;
  s.cylinder = target.cylinder;
  out.solid = s;
  out.p_camera_centre = s.p_camera_top_centre;
  out.packet.p_camera_target = s.p_camera_top_centre;
  out.packet.status = VisionStatus::ObjectOnSurface;
  out.has_position = true;
  const Eigen::Vector3d axis_world = R_world_camera * s.long_axis_camera;
  out.theta_z_rad = std::atan2(axis_world.y(), axis_world.x());
  out.corners_px = {cv::Point2f(r.box_px.tl()), cv::Point2f(r.box_px.br().x, r.box_px.y),
                    cv::Point2f(r.box_px.br()), cv::Point2f(r.box_px.x, r.box_px.br().y)};
  out.inliers = r.pixels;
  out.reason.clear();
}

}  // namespace handover::vision
