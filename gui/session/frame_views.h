#pragma once
// The camera panes' images, made in the engine's worker thread (001 Fig. 7/10: the raw images
// above, the processed results below). No widgets: QImage is painted and written off the GUI
// thread. Everything here runs at the camera rate beside the control loop, so in steady state
// it allocates nothing: images come from an ImagePool (first-touch memory costs ~10 µs per
// 4 KB page, i.e. ~3 ms for a fresh 640×480 RGB image), buffers from a workspace.

#include <Eigen/Core>
#include <QFont>
#include <QImage>
#include <QString>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "engine/robot/rgbd_frame.h"

namespace handover::perception {
struct Percept;
}  // namespace handover::perception
namespace handover::vision {
struct WristDetection;
struct SurfaceDetection;
}  // namespace handover::vision

namespace handover::console {

/// A few QImages of one size and format, handed out for writing only when nobody else holds
/// them: the store and the GUI keep the previous frames (implicit sharing), and writing into
/// a shared QImage would either detach (a fresh allocation) or — through a raw pointer —
/// change what the GUI is painting. Not thread-safe: one pool per producer (pane).
class ImagePool {
 public:
  /// `capacity`: images kept. Four cover the store's newest, the GUI's update in flight, the
  /// pane's current one and the one being written.
  explicit ImagePool(int capacity = 4);

  /// An image of w×h in `format` that nobody else references (QImage::isDetached), its
  /// contents undefined. Allocates only when every kept one of that size is shared (or the
  /// size or format changed). The reference stays valid until the next acquire.
  QImage& acquire(int w, int h, QImage::Format format);

  /// Images allocated so far (diagnostics, tests).
  int allocations() const { return allocations_; }
  int capacity() const { return static_cast<int>(images_.capacity()); }

 private:
  std::vector<QImage> images_;
  std::size_t next_replace_ = 0;  // round robin over shared images once the pool is full
  int allocations_ = 0;
};

/// CV_8UC3 BGR (any stride, ROIs too) → Format_RGB888 in a pooled image; CV_8UC1 is shown
/// grey. A null image for an empty or other input.
QImage bgrToRgbImage(const cv::Mat& bgr, ImagePool& pool);

/// Colour-mapped depth (CV_32FC1 metres, turbo from near_m to far_m, clamped), no reading
/// (0, NaN, inf, negative) black. A null image for an empty or other input.
QImage depthToColourImage(const cv::Mat& depth_m, double near_m, double far_m, ImagePool& pool);

/// What the processed view shows besides the frame (001 Fig. 10).
struct ProcessedOverlay {
  const perception::Percept* percept = nullptr;  ///< nullptr: nothing perceived yet.
  /// The vision pipeline's last results: the wrist model's masks and grasp area, the surface
  /// detector's hit (drawn only when found). nullptr in truth perception, which has only points.
  const vision::WristDetection* wrist = nullptr;
  const vision::SurfaceDetection* surface = nullptr;
  std::optional<Eigen::Vector3d> p_camera_hand;  ///< The body tracker's hand, camera frame.
  double zone0_radius_m = 0.02;                  ///< 000 §3C: zone 0 is |error| < 2 cm.
  QString object_label;  ///< The task object's name, written beside its outline or point.
};

/// Buffers and settings of drawProcessedView, kept by its caller across frames.
struct ProcessedViewWorkspace {
  QFont font;
  int font_px = 0;  // the font's pixel size, chosen for the image height
  QString text;
};

/// The overlay's colours (RGB), public so that tests can find what was drawn.
namespace overlay {
inline constexpr QRgb kHandTint = qRgb(255, 70, 70);
inline constexpr QRgb kObjectTint = qRgb(70, 255, 70);
inline constexpr QRgb kForearmTint = qRgb(70, 130, 255);
inline constexpr QRgb kGraspable = qRgb(40, 230, 120);
inline constexpr QRgb kNotGraspable = qRgb(255, 110, 0);
inline constexpr QRgb kTrackingPoint = qRgb(255, 240, 0);
inline constexpr QRgb kGraspCentre = qRgb(0, 230, 255);
inline constexpr QRgb kHand = qRgb(255, 0, 255);
inline constexpr QRgb kSurfaceOutline = qRgb(255, 180, 60);
inline constexpr QRgb kCentreCross = qRgb(255, 255, 255);
inline constexpr QRgb kZone0 = qRgb(150, 255, 150);
/// The raw image under the overlay is scaled by this (dimmed), so the marks stand out.
inline constexpr double kDim = 0.5;
/// Depth assumed for the zone-0 circle when there is no target (a hand held out at ~0.6 m).
inline constexpr double kZone0DefaultDepthM = 0.6;
}  // namespace overlay

/// The raw image dimmed, with the vision results on it (001 Fig. 10): the wrist model's masks
/// tinted (hand, object, forearm), the grasp area of 000 Eq. 4 labelled graspable or not, the
/// tracking point (Eq. 5) as a marked circle, the grasp centre, the body tracker's hand, the
/// surface object's outline with its ID, the camera-centre cross (where the tracking point
/// should be) with zone 0's circle (000 §3C) at the target's depth, and a status line.
/// Without a colour image the frame's depth size (else the intrinsics') on black is used.
QImage drawProcessedView(const RgbdFrame& frame, const ProcessedOverlay& overlay,
                         ProcessedViewWorkspace& ws, ImagePool& pool);

}  // namespace handover::console
