#include "gui/session/frame_views.h"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QPainter>
#include <QPolygonF>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "engine/perception/perception.h"
#include "engine/vision/surface/surface_detection.h"
#include "engine/vision/vision_status.h"
#include "engine/vision/wrist/wrist_model_detector.h"

namespace handover::console {

namespace {

/// tr() for the processed view's labels (no QObject here; lupdate reads the context).
class ProcessedViewText {
  Q_DECLARE_TR_FUNCTIONS(handover::console::ProcessedView)
};

using Lut = std::array<std::array<unsigned char, 3>, 256>;

/// The depth colour map in RGB order, made once (immutable, so sharing it between threads is
/// safe): turbo is perceptually ordered and keeps near and far apart better than jet.
const Lut& depthColours() {
  static const Lut lut = [] {
    cv::Mat1b ramp(1, 256);
    for (int i = 0; i < 256; ++i)
      ramp(0, i) = static_cast<unsigned char>(i);
    cv::Mat bgr;
    cv::applyColorMap(ramp, bgr, cv::COLORMAP_TURBO);
    Lut out{};
    for (int i = 0; i < 256; ++i) {
      const cv::Vec3b c = bgr.at<cv::Vec3b>(0, i);
      out[static_cast<std::size_t>(i)] = {c[2], c[1], c[0]};
    }
    return out;
  }();
  return lut;
}

/// An OpenCV header over the image's pixels (no copy): OpenCV writes straight into the QImage.
cv::Mat matOver(QImage& image) {
  return cv::Mat(image.height(), image.width(), CV_8UC3, image.bits(),
                 static_cast<std::size_t>(image.bytesPerLine()));
}

/// Blends `colour` half into the pixels of `view` where `mask` is set.
void tint(cv::Mat& view, const cv::Mat1b& mask, QRgb colour) {
  if (mask.empty() || mask.rows != view.rows || mask.cols != view.cols)
    return;
  const int r = qRed(colour), g = qGreen(colour), b = qBlue(colour);
  for (int y = 0; y < view.rows; ++y) {
    const unsigned char* m = mask.ptr<unsigned char>(y);
    unsigned char* p = view.ptr<unsigned char>(y);
    for (int x = 0; x < view.cols; ++x, p += 3) {
      if (m[x] == 0)
        continue;
      p[0] = static_cast<unsigned char>((p[0] + r) >> 1);
      p[1] = static_cast<unsigned char>((p[1] + g) >> 1);
      p[2] = static_cast<unsigned char>((p[2] + b) >> 1);
    }
  }
}

/// Pixel of a camera-frame point, or none behind the camera.
std::optional<QPointF> project(const CameraIntrinsics& K, const Eigen::Vector3d& p_camera) {
  if (!(p_camera.z() > 1e-6) || !p_camera.allFinite())
    return std::nullopt;
  const Eigen::Vector2d uv = K.project(p_camera);
  return QPointF(uv.x(), uv.y());
}

QPoint pixel(const QPointF& p) {
  return QPoint(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

/// Text on a dark box, its baseline-left corner at `at` (kept inside the image).
void label(QPainter& painter, QPointF at, const QString& text, QRgb colour) {
  const QFontMetrics fm = painter.fontMetrics();
  const int w = fm.horizontalAdvance(text) + 4, h = fm.height();
  const QRect bounds = painter.viewport();
  const int x = std::clamp(static_cast<int>(at.x()), 0, std::max(0, bounds.width() - w));
  const int y = std::clamp(static_cast<int>(at.y()) - h, 0, std::max(0, bounds.height() - h));
  painter.fillRect(QRect(x, y, w, h), QColor(0, 0, 0, 150));
  painter.setPen(QColor(colour));
  painter.drawText(QPoint(x + 2, y + fm.ascent()), text);
}

QPen pen(QRgb colour, int width) {
  QPen p{QColor(colour)};
  p.setWidth(width);
  return p;
}

}  // namespace

ImagePool::ImagePool(int capacity) {
  images_.reserve(static_cast<std::size_t>(std::max(1, capacity)));
}

QImage& ImagePool::acquire(int w, int h, QImage::Format format) {
  const auto fits = [&](const QImage& im) {
    return im.width() == w && im.height() == h && im.format() == format;
  };
  for (QImage& im : images_)
    if (fits(im) && im.isDetached())
      return im;
  // Every fitting one is held elsewhere: a new image, in the slot of one of the wrong size,
  // else a new slot, else in place of a held one (its holder keeps its copy; the pool lets go).
  QImage* slot = nullptr;
  for (QImage& im : images_)
    if (!fits(im)) {
      slot = &im;
      break;
    }
  if (slot == nullptr) {
    if (images_.size() < images_.capacity()) {
      slot = &images_.emplace_back();  // within the reserved capacity: no reference moves
    } else {
      slot = &images_[next_replace_ % images_.size()];
      ++next_replace_;
    }
  }
  *slot = QImage(w, h, format);
  ++allocations_;
  return *slot;
}

QImage bgrToRgbImage(const cv::Mat& bgr, ImagePool& pool) {
  if (bgr.empty() || (bgr.type() != CV_8UC3 && bgr.type() != CV_8UC1))
    return {};
  QImage& image = pool.acquire(bgr.cols, bgr.rows, QImage::Format_RGB888);
  if (image.isNull())
    return {};
  cv::Mat rgb = matOver(image);  // bytesPerLine is 4-aligned, not 3·width
  cv::cvtColor(bgr, rgb, bgr.channels() == 3 ? cv::COLOR_BGR2RGB : cv::COLOR_GRAY2RGB);
  return image;
}

QImage depthToColourImage(const cv::Mat& depth_m, double near_m, double far_m, ImagePool& pool) {
  if (depth_m.empty() || depth_m.type() != CV_32FC1)
    return {};
  QImage& image = pool.acquire(depth_m.cols, depth_m.rows, QImage::Format_RGB888);
  if (image.isNull())
    return {};
  const Lut& lut = depthColours();
  const float near_f = static_cast<float>(near_m);
  const float scale = static_cast<float>(255.0 / std::max(far_m - near_m, 1e-6));
  const float inf = std::numeric_limits<float>::infinity();
  unsigned char* bits = image.bits();
  const qsizetype stride = image.bytesPerLine();
  // One pass, straight into the image: no intermediate 8-bit or colour buffer to keep.
  for (int y = 0; y < depth_m.rows; ++y) {
    const float* d = depth_m.ptr<float>(y);
    unsigned char* p = bits + y * stride;
    for (int x = 0; x < depth_m.cols; ++x, p += 3) {
      const float z = d[x];
      if (!(z > 0.0f) || !(z < inf)) {  // no reading (also NaN, inf): black
        p[0] = p[1] = p[2] = 0;
        continue;
      }
      const float t = (z - near_f) * scale;
      const int i = t <= 0.0f ? 0 : t >= 255.0f ? 255 : static_cast<int>(t + 0.5f);
      const auto& c = lut[static_cast<std::size_t>(i)];
      p[0] = c[0];
      p[1] = c[1];
      p[2] = c[2];
    }
  }
  return image;
}

QImage drawProcessedView(const RgbdFrame& frame, const ProcessedOverlay& overlay,
                         ProcessedViewWorkspace& ws, ImagePool& pool) {
  const bool has_colour = !frame.bgr.empty() && frame.bgr.type() == CV_8UC3;
  int w = frame.intrinsics.width, h = frame.intrinsics.height;
  if (has_colour) {
    w = frame.bgr.cols;
    h = frame.bgr.rows;
  } else if (!frame.depth_m.empty()) {
    w = frame.depth_m.cols;
    h = frame.depth_m.rows;
  }
  if (w <= 0 || h <= 0)
    return {};
  QImage& image = pool.acquire(w, h, QImage::Format_RGB888);
  if (image.isNull())
    return {};

  // The raw image, dimmed, then the masks tinted into it (per pixel, before any painter).
  cv::Mat view = matOver(image);
  if (has_colour) {
    cv::cvtColor(frame.bgr, view, cv::COLOR_BGR2RGB);
    view.convertTo(view, -1, overlay::kDim);  // in place: same size and type
  } else {
    view.setTo(cv::Scalar::all(0));
  }
  const perception::Percept* percept = overlay.percept;
  const vision::WristDetection* wrist = overlay.wrist;
  const vision::SurfaceDetection* surface = overlay.surface;
  if (surface != nullptr && !surface->found())
    surface = nullptr;
  if (wrist != nullptr) {
    tint(view, wrist->forearm_mask, overlay::kForearmTint);
    tint(view, wrist->hand_mask, overlay::kHandTint);
    tint(view, wrist->object_mask, overlay::kObjectTint);
  }
  if (surface != nullptr)
    tint(view, surface->mask, overlay::kObjectTint);

  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing, false);  // crisp marks, exact colours, cheap
  const int font_px = std::max(10, h / 32);
  if (ws.font_px != font_px) {
    ws.font_px = font_px;
    ws.font.setPixelSize(font_px);
  }
  painter.setFont(ws.font);
  const CameraIntrinsics& K = frame.intrinsics;

  // The grasp area GA of 000 Eq. 4: where the fingers would close, and whether they fit.
  if (wrist != nullptr && wrist->grasp.band_px.area() > 0) {
    const cv::Rect& b = wrist->grasp.band_px;
    const QRgb c = wrist->grasp.graspable ? overlay::kGraspable : overlay::kNotGraspable;
    painter.setPen(pen(c, 2));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(QRect(b.x, b.y, b.width, b.height));
    label(painter, QPointF(b.x, b.y - 2),
          wrist->grasp.graspable ? ProcessedViewText::tr("graspable")
                                 : ProcessedViewText::tr("not graspable"),
          c);
  }

  // The surface object found by its features (000 §3A, Fig. 6), with its ID.
  if (surface != nullptr) {
    std::array<QPointF, 4> corners;
    for (std::size_t i = 0; i < corners.size(); ++i)
      corners[i] = QPointF(surface->corners_px[i].x, surface->corners_px[i].y);
    painter.setPen(pen(overlay::kSurfaceOutline, 2));
    painter.setBrush(Qt::NoBrush);
    painter.drawPolygon(corners.data(), static_cast<int>(corners.size()));
    const QString name = overlay.object_label.isEmpty()
                             ? QString::fromStdString(surface->object_name)
                             : overlay.object_label;
    const auto top =
        std::min_element(corners.begin(), corners.end(),
                         [](const QPointF& a, const QPointF& b) { return a.y() < b.y(); });
    label(painter, QPointF(top->x(), top->y() - 2),
          ProcessedViewText::tr("%1 (ID %2)").arg(name).arg(surface->object_id),
          overlay::kSurfaceOutline);
  }

  // Where the target should be (the camera centre) and zone 0 around it (000 §3C: |error|
  // < 2 cm means arrived), drawn at the target's depth: a 2 cm radius is f·0.02/z pixels.
  const bool has_target = percept != nullptr && vision::hasTarget(percept->packet.status) &&
                          percept->packet.p_camera_target.z() > 1e-6;
  const double z = has_target ? percept->packet.p_camera_target.z() : overlay::kZone0DefaultDepthM;
  const QPointF centre(K.cx, K.cy);
  painter.setBrush(Qt::NoBrush);
  painter.setPen(pen(overlay::kZone0, 1));
  painter.drawEllipse(centre, K.fx * overlay.zone0_radius_m / z, K.fy * overlay.zone0_radius_m / z);
  painter.setPen(pen(overlay::kCentreCross, 1));
  const double arm = std::max(6.0, h / 48.0);
  painter.drawLine(QPointF(K.cx - arm, K.cy), QPointF(K.cx + arm, K.cy));
  painter.drawLine(QPointF(K.cx, K.cy - arm), QPointF(K.cx, K.cy + arm));

  // The body tracker's hand: a square (a different sensor than the camera's points).
  if (overlay.p_camera_hand) {
    if (const auto uv = project(K, *overlay.p_camera_hand)) {
      const QPoint p = pixel(*uv);
      painter.setPen(pen(overlay::kHand, 2));
      painter.drawRect(QRect(p.x() - 7, p.y() - 7, 14, 14));
      label(painter, QPointF(p.x() + 10, p.y() + 16), ProcessedViewText::tr("hand"),
            overlay::kHand);
    }
  }

  if (percept != nullptr) {
    // The grasp centre (GA's middle, where a centred grip goes): a small diamond.
    if (percept->p_camera_grasp_centre) {
      if (const auto uv = project(K, *percept->p_camera_grasp_centre)) {
        const QPoint p = pixel(*uv);
        const std::array<QPoint, 4> diamond{QPoint(p.x(), p.y() - 5), QPoint(p.x() + 5, p.y()),
                                            QPoint(p.x(), p.y() + 5), QPoint(p.x() - 5, p.y())};
        painter.setPen(pen(overlay::kGraspCentre, 1));
        painter.setBrush(QColor(overlay::kGraspCentre));
        painter.drawPolygon(diamond.data(), static_cast<int>(diamond.size()));
        painter.setBrush(Qt::NoBrush);
      }
    }
    // The tracking point of 000 Eq. 1/5: a circle with its centre marked.
    if (has_target) {
      if (const auto uv = project(K, percept->packet.p_camera_target)) {
        const QPoint p = pixel(*uv);
        painter.setPen(pen(overlay::kTrackingPoint, 2));
        painter.drawEllipse(QPoint(p.x(), p.y()), 8, 8);
        painter.fillRect(QRect(p.x() - 1, p.y() - 1, 3, 3), QColor(overlay::kTrackingPoint));
        if (!overlay.object_label.isEmpty() && surface == nullptr)
          label(painter, QPointF(p.x() + 11, p.y() - 4), overlay.object_label,
                overlay::kTrackingPoint);
      }
    }
  }

  // The status line: vision_status of the packet (000 Eq. 1) and why there is no target.
  if (percept == nullptr) {
    ws.text = ProcessedViewText::tr("nothing perceived yet");
  } else {
    const std::string_view status = vision::statusName(percept->packet.status);
    const QString status_text =
        QString::fromLatin1(status.data(), static_cast<qsizetype>(status.size()));
    ws.text = percept->reason.empty() ? status_text
                                      : ProcessedViewText::tr("%1: %2").arg(
                                            status_text, QString::fromStdString(percept->reason));
  }
  const QFontMetrics fm = painter.fontMetrics();
  const int line_h = fm.height() + 4;
  painter.fillRect(QRect(0, h - line_h, w, line_h), QColor(0, 0, 0, 170));
  painter.setPen(QColor(Qt::white));
  painter.drawText(QPoint(4, h - line_h + 2 + fm.ascent()),
                   fm.elidedText(ws.text, Qt::ElideRight, w - 8));
  painter.end();
  return image;
}

}  // namespace handover::console
