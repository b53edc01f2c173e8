#include <QJsonArray>
#include <opencv2/imgproc.hpp>

#include "engine/vision/tools/tool_detector.h"

namespace handover::vision::tool {

QJsonObject packetJson(const DetectionBase& result) {
  const VisionPacket& p = result.packet;
  QJsonObject packet;
  // 000 Eq. 1: [Obj_x, Obj_y, Obj_z, time_dif, vision_status], in SI units and the camera frame.
  packet["obj_x_m"] = p.p_camera_target.x();
  packet["obj_y_m"] = p.p_camera_target.y();
  packet["obj_z_m"] = p.p_camera_target.z();
  packet["time_dif_s"] = p.time_dif_s;
  packet["vision_status"] =
      QString::fromUtf8(statusName(p.status).data(), static_cast<int>(statusName(p.status).size()));
  packet["vision_status_code"] = static_cast<int>(p.status);
  QJsonObject json;
  json["packet"] = packet;
  json["stamp_s"] = result.stamp_s;
  if (!result.reason.empty())
    json["reason"] = QString::fromStdString(result.reason);
  return json;
}

void drawMask(cv::Mat& overlay, const cv::Mat& mask, const cv::Scalar& bgr) {
  if (mask.empty() || mask.size() != overlay.size())
    return;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::Mat tint(overlay.size(), overlay.type(), bgr);
  cv::Mat blended;
  cv::addWeighted(overlay, 0.6, tint, 0.4, 0.0, blended);
  blended.copyTo(overlay, mask);
  cv::drawContours(overlay, contours, -1, bgr, 2);
}

void drawPoint(cv::Mat& overlay, const cv::Point2d& px, const cv::Scalar& bgr) {
  if (px.x < 0 || px.y < 0)
    return;
  const cv::Point p(cvRound(px.x), cvRound(px.y));
  cv::drawMarker(overlay, p, bgr, cv::MARKER_CROSS, 18, 2);
  cv::circle(overlay, p, 5, bgr, 1);
}

void drawStatus(cv::Mat& overlay, const DetectionBase& result) {
  std::string text(statusName(result.packet.status));
  if (hasTarget(result.packet.status) && result.packet.p_camera_target.z() > 0.0) {
    char xyz[64];
    const Eigen::Vector3d& p = result.packet.p_camera_target;
    std::snprintf(xyz, sizeof xyz, "  (%.3f, %.3f, %.3f) m", p.x(), p.y(), p.z());
    text += xyz;
  }
  if (!result.reason.empty()) {
    text += ": " + result.reason;
  }
  cv::putText(overlay, text, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 3);
  cv::putText(overlay, text, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 1);
  // The camera centre and the zone-0 circle of 000 Eq. 6 are where the servo wants the point.
  const cv::Point centre(overlay.cols / 2, overlay.rows / 2);
  cv::drawMarker(overlay, centre, cv::Scalar(255, 255, 0), cv::MARKER_CROSS, 24, 1);
}

}  // namespace handover::vision::tool
