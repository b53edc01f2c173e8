// handover-vision --detector pointing: the object a finger points at (002 Eq. 1–2, Fig. 8).

#include <QJsonArray>
#include <opencv2/imgproc.hpp>

#include "engine/vision/pointing/pointing_detector.h"
#include "engine/vision/tools/tool_detector.h"

namespace handover::vision::tool {

namespace {

class PointingTool : public ToolDetector {
 public:
  FrameNeeds needs() const override { return FrameNeeds::RgbAndDepth; }
  void run(const RgbdFrame& frame, QJsonObject& json, cv::Mat& overlay) override {
    const PointingResult& r = detector_.detect(frame);
    const QJsonObject packet = packetJson(r);
    for (auto it = packet.begin(); it != packet.end(); ++it)
      json[it.key()] = it.value();
    json["hand_found"] = r.hand_found;
    json["fingertip_found"] = r.fingertip_found;
    if (r.fingertip_found) {
      json["fingertip_px"] = QJsonArray{r.fingertip_px.x, r.fingertip_px.y};
      json["hand_centroid_px"] = QJsonArray{r.hand_centroid_px.x, r.hand_centroid_px.y};
      json["direction_px"] = QJsonArray{r.direction_px.x(), r.direction_px.y()};
    }
    if (r.object_found)
      json["object_centroid_px"] = QJsonArray{r.object_centroid_px.x, r.object_centroid_px.y};

    drawMask(overlay, detector_.handMask(), cv::Scalar(255, 120, 0));
    if (r.fingertip_found) {
      std::vector<cv::Point> ray;
      for (const cv::Point2d& p : r.ray_px)
        ray.emplace_back(cvRound(p.x), cvRound(p.y));
      cv::polylines(overlay, ray, true, cv::Scalar(0, 255, 255), 1);
      cv::arrowedLine(overlay, r.hand_centroid_px, r.fingertip_px, cv::Scalar(0, 0, 255), 2);
    }
    if (r.object_found) {
      drawMask(overlay, r.object_mask, cv::Scalar(0, 200, 0));
      drawPoint(overlay, r.object_centroid_px, cv::Scalar(255, 0, 255));
    }
    drawStatus(overlay, r);
  }

 private:
  PointingDetector detector_;
};

}  // namespace

std::unique_ptr<ToolDetector> makePointingTool(const ToolOptions&) {
  return std::make_unique<PointingTool>();
}

}  // namespace handover::vision::tool
