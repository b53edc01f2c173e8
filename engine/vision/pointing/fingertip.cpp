#include "engine/vision/pointing/fingertip.h"

#include <algorithm>
#include <cmath>

namespace handover::vision {

namespace {

/// Twice the signed (shoelace) area: > 0 when the contour runs counter-clockwise in axes
/// with y up, i.e. clockwise as an image (y down) shows it.
double orientedArea2(std::span<const cv::Point> c) {
  double a = 0.0;
  const std::size_t n = c.size();
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point& p = c[i];
    const cv::Point& q = c[(i + 1) % n];
    a += static_cast<double>(p.x) * q.y - static_cast<double>(q.x) * p.y;
  }
  return a;
}

const cv::Point& at(std::span<const cv::Point> c, long i) {
  const long n = static_cast<long>(c.size());
  return c[static_cast<std::size_t>(((i % n) + n) % n)];
}

bool nearBorder(const cv::Point& p, const cv::Rect& frame, int margin) {
  return p.x < frame.x + margin || p.y < frame.y + margin ||
         p.x >= frame.x + frame.width - margin || p.y >= frame.y + frame.height - margin;
}

}  // namespace

double tipCosine(std::span<const cv::Point> c, int i, int span) {
  const cv::Point2d t = at(c, i);
  const cv::Point2d a = cv::Point2d(at(c, static_cast<long>(i) - span)) - t;
  const cv::Point2d b = cv::Point2d(at(c, static_cast<long>(i) + span)) - t;
  const double na = std::hypot(a.x, a.y);
  const double nb = std::hypot(b.x, b.y);
  if (na < 1e-9 || nb < 1e-9)
    return -1.0;
  return (a.x * b.x + a.y * b.y) / (na * nb);  // 002 Eq. 1
}

double tipConvexity(std::span<const cv::Point> c, int i, int span) {
  const cv::Point2d t = at(c, i);
  const cv::Point2d a = cv::Point2d(at(c, static_cast<long>(i) - span)) - t;
  const cv::Point2d b = cv::Point2d(at(c, static_cast<long>(i) + span)) - t;
  const double cross = a.x * b.y - a.y * b.x;  // 002 Eq. 2
  // At a convex corner of a contour with positive shoelace area the cross product is negative;
  // flip it so that Eq. 2's "> 0" means convex for either orientation.
  return orientedArea2(c) > 0.0 ? -cross : cross;
}

Fingertip findFingertip(std::span<const cv::Point> c, const FingertipParams& p,
                        const cv::Rect& frame) {
  Fingertip best;
  const int n = static_cast<int>(c.size());
  if (n < 2 * p.span_px + 3)
    return best;  // too short a contour to hold a finger at this span
  const bool flip = orientedArea2(c) > 0.0;
  for (int i = 0; i < n; ++i) {
    if (nearBorder(c[static_cast<std::size_t>(i)], frame, p.border_px))
      continue;
    const double cos_theta = tipCosine(c, i, p.span_px);
    if (cos_theta <= p.cos_min)
      continue;
    ++best.acute_points;
    const cv::Point2d t = c[static_cast<std::size_t>(i)];
    const cv::Point2d a = cv::Point2d(at(c, static_cast<long>(i) - p.span_px)) - t;
    const cv::Point2d b = cv::Point2d(at(c, static_cast<long>(i) + p.span_px)) - t;
    const double cross = a.x * b.y - a.y * b.x;
    if ((flip ? -cross : cross) <= 0.0)
      continue;  // Eq. 2: a valley, not a tip
    if (cos_theta > best.cos_theta) {
      best.found = true;
      best.index = i;
      best.tip_px = c[static_cast<std::size_t>(i)];
      best.cos_theta = cos_theta;
    }
  }
  return best;
}

void findTipCandidates(std::span<const cv::Point> c, const FingertipParams& p,
                       const cv::Rect& frame, std::vector<TipCandidate>& out) {
  out.clear();
  const int n = static_cast<int>(c.size());
  if (n < 2 * p.span_px + 3)
    return;
  const bool flip = orientedArea2(c) > 0.0;
  auto accepted = [&](int i, double* cos_out) {
    if (nearBorder(c[static_cast<std::size_t>(i)], frame, p.border_px))
      return false;
    const double cos_theta = tipCosine(c, i, p.span_px);
    if (cos_theta <= p.cos_min)
      return false;
    const cv::Point2d t = c[static_cast<std::size_t>(i)];
    const cv::Point2d a = cv::Point2d(at(c, static_cast<long>(i) - p.span_px)) - t;
    const cv::Point2d b = cv::Point2d(at(c, static_cast<long>(i) + p.span_px)) - t;
    const double cross = a.x * b.y - a.y * b.x;
    *cos_out = cos_theta;
    return (flip ? -cross : cross) > 0.0;  // Eq. 2
  };
  // Start the scan where a run cannot be cut in two: at a point that is not accepted.
  int start = -1;
  double cos_i = 0.0;
  for (int i = 0; i < n && start < 0; ++i) {
    if (!accepted(i, &cos_i))
      start = i;
  }
  if (start < 0)
    return;  // every point acute: no shape a finger makes
  TipCandidate run;
  bool in_run = false;
  for (int k = 1; k <= n; ++k) {
    const int i = (start + k) % n;
    const bool ok = k < n && accepted(i, &cos_i);
    if (ok && (!in_run || cos_i > run.tip.cos_theta)) {
      run.tip.found = true;
      run.tip.index = i;
      run.tip.tip_px = c[static_cast<std::size_t>(i)];
      run.tip.cos_theta = cos_i;
    }
    if (!ok && in_run) {
      const cv::Point2d t = run.tip.tip_px;
      const cv::Point2d a = cv::Point2d(at(c, static_cast<long>(run.tip.index) - p.span_px)) - t;
      const cv::Point2d b = cv::Point2d(at(c, static_cast<long>(run.tip.index) + p.span_px)) - t;
      const cv::Point2d bisector = a / std::hypot(a.x, a.y) + b / std::hypot(b.x, b.y);
      const double len = std::hypot(bisector.x, bisector.y);
      run.outward = len > 1e-9 ? -bisector / len : cv::Point2d(0, 0);
      out.push_back(run);
      run = TipCandidate{};
    }
    in_run = ok;
  }
  std::sort(out.begin(), out.end(), [](const TipCandidate& x, const TipCandidate& y) {
    return x.tip.cos_theta > y.tip.cos_theta;
  });
}

}  // namespace handover::vision
