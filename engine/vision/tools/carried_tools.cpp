// handover-vision --detector skin | hand | wrist: the object carried by a hand (000 §3A: skin
// colour, Eq. 2; the depth-only wrist model, Eq. 3) and the load-free hand (000 Fig. 4d).

#include <QJsonArray>
#include <opencv2/imgproc.hpp>

#include "engine/vision/skin/load_free_hand_detector.h"
#include "engine/vision/skin/skin_carried_object_detector.h"
#include "engine/vision/tools/tool_detector.h"
#include "engine/vision/wrist/wrist_model_detector.h"

namespace handover::vision::tool {

namespace {

const cv::Scalar kObjectColour(0, 200, 255);
const cv::Scalar kHandColour(255, 120, 0);
const cv::Scalar kPointColour(255, 0, 255);

void merge(QJsonObject& into, const QJsonObject& from) {
  for (auto it = from.begin(); it != from.end(); ++it)
    into[it.key()] = it.value();
}

QJsonObject graspJson(const GraspArea& g) {
  QJsonObject o;
  o["graspable"] = g.graspable;
  o["width_m"] = g.width_m;
  o["height_m"] = g.height_m;
  o["object_width_m"] = g.object_width_m;
  o["object_height_m"] = g.object_height_m;
  o["tracking_px"] = QJsonArray{g.tracking_px.x, g.tracking_px.y};
  return o;
}

void drawGrasp(cv::Mat& overlay, const GraspArea& g) {
  if (g.band_px.area() > 0)
    cv::rectangle(overlay, g.band_px, g.graspable ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 0, 255),
                  1);
  drawPoint(overlay, g.tracking_px, kPointColour);
}

class SkinTool : public ToolDetector {
 public:
  FrameNeeds needs() const override { return FrameNeeds::RgbAndDepth; }
  void run(const RgbdFrame& frame, QJsonObject& json, cv::Mat& overlay) override {
    const CarriedObjectDetection& r = detector_.detect(frame);
    merge(json, packetJson(r));
    if (r.packet.status == VisionStatus::ObjectSegmented)
      json["grasp"] = graspJson(r.grasp);
    json["face_seen"] = r.face_seen;
    json["skin_adapted"] = r.skin.updated_at_s >= 0.0;
    drawMask(overlay, r.hand_mask, kHandColour);
    drawMask(overlay, r.object_mask, kObjectColour);
    if (r.roi.area() > 0)
      cv::rectangle(overlay, r.roi, cv::Scalar(200, 200, 200), 1);
    if (r.face_px.area() > 0)
      cv::rectangle(overlay, r.face_px, cv::Scalar(0, 255, 255), 2);
    drawGrasp(overlay, r.grasp);
    drawStatus(overlay, r);
  }

 private:
  SkinCarriedObjectDetector detector_;
};

class HandTool : public ToolDetector {
 public:
  FrameNeeds needs() const override { return FrameNeeds::RgbAndDepth; }
  void run(const RgbdFrame& frame, QJsonObject& json, cv::Mat& overlay) override {
    const HandDetection& r = detector_.detect(frame);
    merge(json, packetJson(r));
    json["centre_px"] = QJsonArray{r.centre_px.x, r.centre_px.y};
    drawMask(overlay, r.hand_mask, kHandColour);
    drawPoint(overlay, r.centre_px, kPointColour);
    drawStatus(overlay, r);
  }

 private:
  LoadFreeHandDetector detector_;
};

class WristTool : public ToolDetector {
 public:
  FrameNeeds needs() const override { return FrameNeeds::Depth; }
  void run(const RgbdFrame& frame, QJsonObject& json, cv::Mat& overlay) override {
    const WristDetection& r = detector_.detect(frame);
    merge(json, packetJson(r));
    if (r.packet.status == VisionStatus::ObjectSegmented)
      json["grasp"] = graspJson(r.grasp);
    json["sections"] = r.sections;
    json["forearm_sections"] = r.forearm_sections;
    drawMask(overlay, r.forearm_mask, cv::Scalar(180, 80, 180));
    drawMask(overlay, r.hand_mask, kHandColour);
    drawMask(overlay, r.object_mask, kObjectColour);
    if (r.found())
      cv::line(overlay, r.wrist_px[0], r.wrist_px[1], cv::Scalar(0, 0, 255), 2);
    drawGrasp(overlay, r.grasp);
    drawStatus(overlay, r);
  }

 private:
  WristModelDetector detector_;
};

}  // namespace

std::unique_ptr<ToolDetector> makeSkinTool(const ToolOptions&) {
  return std::make_unique<SkinTool>();
}
std::unique_ptr<ToolDetector> makeHandTool(const ToolOptions&) {
  return std::make_unique<HandTool>();
}
std::unique_ptr<ToolDetector> makeWristTool(const ToolOptions&) {
  return std::make_unique<WristTool>();
}

}  // namespace handover::vision::tool
