#pragma once
// One detector as the handover-vision command line drives it: what it needs of a frame, and
// one call per frame that reports JSON and draws an overlay. Each detector family has its own
// adapter file; the tool only knows this interface.

#include <QJsonObject>
#include <QString>
#include <memory>
#include <opencv2/core.hpp>

#include "engine/robot/rgbd_frame.h"
#include "engine/vision/frame_check.h"
#include "engine/vision/vision_packet.h"

namespace handover::vision::tool {

struct ToolOptions {
  QString detector;
  QString db_dir;        ///< --db
  QString object_image;  ///< --object-image
  QString target;        ///< --object: which database object to look for
};

class ToolDetector {
 public:
  virtual ~ToolDetector() = default;
  virtual FrameNeeds needs() const = 0;
  /// Processes one frame; fills `json` with the detector's fields and draws on `overlay`
  /// (a copy of the frame's colour image, or of its colour-mapped depth without one).
  virtual void run(const RgbdFrame& frame, QJsonObject& json, cv::Mat& overlay) = 0;
};

/// Throws std::runtime_error with a message for the user (bad database, unknown object, …).
std::unique_ptr<ToolDetector> makeSurfaceTool(const ToolOptions& options);
std::unique_ptr<ToolDetector> makeSkinTool(const ToolOptions& options);
std::unique_ptr<ToolDetector> makeHandTool(const ToolOptions& options);
std::unique_ptr<ToolDetector> makeWristTool(const ToolOptions& options);
std::unique_ptr<ToolDetector> makePointingTool(const ToolOptions& options);

/// The packet of 000 Eq. 1 plus stamp and reason, as every line of the tool prints it.
QJsonObject packetJson(const DetectionBase& result);
/// Draws a mask's outline and a tracking point, and the status text, in one style for all.
void drawMask(cv::Mat& overlay, const cv::Mat& mask, const cv::Scalar& bgr);
void drawPoint(cv::Mat& overlay, const cv::Point2d& px, const cv::Scalar& bgr);
void drawStatus(cv::Mat& overlay, const DetectionBase& result);

}  // namespace handover::vision::tool
