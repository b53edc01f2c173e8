#include "engine/vision/surface/edge_refine.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace handover::vision {
namespace {

struct Line {
  cv::Point2f p, d;  // point and unit direction
};

bool intersect(const Line& a, const Line& b, cv::Point2f& out) {
  const float den = a.d.x * b.d.y - a.d.y * b.d.x;
  if (std::abs(den) < 1e-6f)
    return false;
  const cv::Point2f w = b.p - a.p;
  const float t = (w.x * b.d.y - w.y * b.d.x) / den;
  out = a.p + t * a.d;
  return true;
}

}  // namespace

int refineQuadEdges(const cv::Mat& gray, std::array<cv::Point2f, 4>& quad,
                    const SurfaceParams& params, EdgeRefineWorkspace& ws) {
  const double shift = params.max_edge_shift_px;
  cv::Rect roi = cv::boundingRect(std::vector<cv::Point2f>(quad.begin(), quad.end()));
  roi -= cv::Point(static_cast<int>(shift) + 3, static_cast<int>(shift) + 3);
  roi += cv::Size(2 * static_cast<int>(shift) + 6, 2 * static_cast<int>(shift) + 6);
  roi &= cv::Rect(0, 0, gray.cols, gray.rows);
  if (roi.width < 8 || roi.height < 8)
    return 0;
  cv::Canny(gray(roi), ws.edges, params.canny_low, params.canny_high);
  // Closing bridges the one-pixel gaps noise leaves in an edge, so PPHT sees whole segments.
  cv::morphologyEx(ws.edges, ws.closed, cv::MORPH_CLOSE,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  double min_side = 1e9;
  for (int i = 0; i < 4; ++i)
    min_side = std::min<double>(min_side, cv::norm(quad[(i + 1) % 4] - quad[i]));
  cv::HoughLinesP(ws.closed, ws.lines, 1.0, CV_PI / 180.0, 15, std::max(10.0, 0.25 * min_side),
                  4.0);
  const cv::Point2f offset(static_cast<float>(roi.x), static_cast<float>(roi.y));

  std::array<Line, 4> sides{};
  int moved = 0;
  for (int i = 0; i < 4; ++i) {
    const cv::Point2f a = quad[i], b = quad[(i + 1) % 4];
    const float length = static_cast<float>(cv::norm(b - a));
    const cv::Point2f d = (b - a) / length, n(-d.y, d.x);
    sides[i] = {a, d};
    ws.support.clear();
    float supported = 0.0f;
    for (const cv::Vec4i& l : ws.lines) {
      const cv::Point2f p =
          cv::Point2f(static_cast<float>(l[0]), static_cast<float>(l[1])) + offset;
      const cv::Point2f q =
          cv::Point2f(static_cast<float>(l[2]), static_cast<float>(l[3])) + offset;
      const cv::Point2f s = q - p;
      const float s_len = static_cast<float>(cv::norm(s));
      if (s_len < 1.0f ||
          std::abs(s.x * d.y - s.y * d.x) / s_len > std::sin(params.max_edge_angle_rad))
        continue;
      if (std::abs((p - a).dot(n)) > shift || std::abs((q - a).dot(n)) > shift)
        continue;
      const float t = ((p + q) * 0.5f - a).dot(d);
      if (t < 0.0f || t > length)
        continue;
      supported += s_len;
      ws.support.push_back(p);
      ws.support.push_back(q);
    }
    if (supported < 0.3f * length || ws.support.size() < 2)
      continue;
    cv::Vec4f fit;
    cv::fitLine(ws.support, fit, cv::DIST_HUBER, 0, 0.01, 0.01);
    cv::Point2f fd(fit[0], fit[1]);
    if (fd.dot(d) < 0)
      fd = -fd;
    sides[i] = {cv::Point2f(fit[2], fit[3]), fd};
    ++moved;
  }
  if (moved == 0)
    return 0;
  std::array<cv::Point2f, 4> refined = quad;
  for (int i = 0; i < 4; ++i) {
    cv::Point2f c;
    // Corner i joins side i−1 (ending at it) and side i (starting at it).
    if (intersect(sides[(i + 3) % 4], sides[i], c) && cv::norm(c - quad[i]) <= 2.0 * shift)
      refined[i] = c;
  }
  quad = refined;
  return moved;
}

}  // namespace handover::vision
