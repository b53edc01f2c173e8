// handover-vision --detector surface: a database object on a flat surface (000 §3A, Fig. 6).
// Without --object every object of the database is looked for, each with its own detector
// (so each keeps its own lock over a sequence), and every one found is reported.

#include <QJsonArray>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "engine/vision/surface/resource_dir.h"
#include "engine/vision/surface/surface_object_detector.h"
#include "engine/vision/tools/tool_detector.h"

namespace handover::vision::tool {

namespace {

class SurfaceTool : public ToolDetector {
 public:
  SurfaceTool(std::shared_ptr<const ObjectDatabase> db, const QString& target) {
    detectors_.reserve(db->entries().size());
    if (!target.isEmpty()) {
      detectors_.emplace_back(db);
      detectors_.back().setTarget(target.toStdString());  // throws naming an unknown object
      return;
    }
    for (const ObjectEntry& e : db->entries()) {
      detectors_.emplace_back(db);
      detectors_.back().setTarget(std::to_string(e.id));
    }
  }
  FrameNeeds needs() const override { return FrameNeeds::Rgb; }

  void run(const RgbdFrame& frame, QJsonObject& json, cv::Mat& overlay) override {
    // The best-supported detection is the frame's packet; all found objects are listed.
    const SurfaceDetection* best = nullptr;
    QJsonArray found;
    for (SurfaceObjectDetector& d : detectors_) {
      const SurfaceDetection& r = d.detect(frame);
      if (!r.found()) {
        if (best == nullptr || (!best->found() && best->reason.empty()))
          best = &r;
        continue;
      }
      found.append(describe(r));
      if (best == nullptr || !best->found() || r.inliers > best->inliers)
        best = &r;
    }
    if (best == nullptr)
      return;
    QJsonObject packet = packetJson(*best);
    for (auto it = packet.begin(); it != packet.end(); ++it)
      json[it.key()] = it.value();
    QJsonObject own = describe(*best);
    for (auto it = own.begin(); it != own.end(); ++it)
      json[it.key()] = it.value();
    if (detectors_.size() > 1)
      json["found"] = found;
    for (const SurfaceObjectDetector& d : detectors_)
      draw(d.last(), frame.intrinsics, overlay);
    drawStatus(overlay, *best);
  }

 private:
  static QJsonObject describe(const SurfaceDetection& r) {
    QJsonObject o;
    o["object_id"] = r.object_id;
    o["object_name"] = QString::fromStdString(r.object_name);
    if (!r.found())
      return o;
    QJsonArray corners;
    for (const cv::Point2f& c : r.corners_px)
      corners.append(QJsonArray{c.x, c.y});
    o["corners_px"] = corners;
    o["theta_z_rad"] = r.theta_z_rad;
    o["inliers"] = r.inliers;
    o["tracking"] = r.tracking;
    o["face"] = QString::fromStdString(r.face);
    o["has_position"] = r.has_position;
    return o;
  }

  static void draw(const SurfaceDetection& r, const CameraIntrinsics& K, cv::Mat& overlay) {
    if (!r.found())
      return;
    const cv::Scalar colour(0, 220, 0);
    drawMask(overlay, r.mask, colour);
    std::vector<cv::Point> quad;
    for (const cv::Point2f& c : r.corners_px)
      quad.emplace_back(cvRound(c.x), cvRound(c.y));
    cv::polylines(overlay, quad, true, cv::Scalar(0, 0, 255), 2);
    const cv::Point label = quad[0] + cv::Point(4, -6);
    cv::putText(overlay, std::to_string(r.object_id) + " " + r.object_name, label,
                cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 255), 2);
    if (r.has_position && r.p_camera_centre.z() > 0.0) {
      const Eigen::Vector2d uv = K.project(r.p_camera_centre);
      drawPoint(overlay, {uv.x(), uv.y()}, cv::Scalar(255, 0, 255));
    }
  }

  std::vector<SurfaceObjectDetector> detectors_;
};

}  // namespace

std::unique_ptr<ToolDetector> makeSurfaceTool(const ToolOptions& options) {
  std::shared_ptr<const ObjectDatabase> db;
  if (!options.object_image.isEmpty()) {
    const cv::Mat image = cv::imread(options.object_image.toStdString(), cv::IMREAD_COLOR);
    if (image.empty())
      throw std::runtime_error("cannot read an image from " + options.object_image.toStdString());
    const std::string name = std::filesystem::path(options.object_image.toStdString()).stem();
    db = std::make_shared<const ObjectDatabase>(ObjectDatabase::fromImage(image, 1, name));
  } else {
    const std::filesystem::path dir = options.db_dir.isEmpty()
                                          ? defaultObjectDbDir()
                                          : std::filesystem::path(options.db_dir.toStdString());
    db = std::make_shared<const ObjectDatabase>(ObjectDatabase::load(dir));
  }
  if (db->empty())
    throw std::runtime_error("the object database is empty");
  return std::make_unique<SurfaceTool>(db, options.target);
}

}  // namespace handover::vision::tool
