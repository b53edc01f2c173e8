#include "sim/tools/frame_dump.h"

#include <QJsonDocument>
#include <QSaveFile>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "engine/robot/depth_io.h"

namespace handover::sim {
namespace {

std::string frameName(std::string_view prefix, int frame) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*s_%05d", static_cast<int>(prefix.size()), prefix.data(),
                frame);
  return buf;
}

void writeJson(const std::filesystem::path& path, const QJsonObject& json) {
  // QSaveFile: a reader never sees a half-written file.
  QSaveFile file(QString::fromStdString(path.string()));
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(QJsonDocument(json).toJson(QJsonDocument::Indented)) < 0 || !file.commit()) {
    throw std::runtime_error("cannot write " + path.string() + ": " +
                             file.errorString().toStdString());
  }
}

}  // namespace

FrameDump::FrameDump(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec)
    throw std::runtime_error("cannot create dump folder " + dir_.string() + ": " + ec.message());
}

void FrameDump::write(std::string_view camera, int frame, const RgbdFrame& rgbd) {
  const std::string base = (dir_ / frameName(camera, frame)).string();
  if (!cv::imwrite(base + "_rgb.png", rgbd.bgr))
    throw std::runtime_error("cannot write " + base + "_rgb.png");
  writeDepthPngMm(base + "_depth.png", rgbd.depth_m);
  colourMapDepth(rgbd.depth_m, colour_depth_);
  if (!cv::imwrite(base + "_depth_colour.png", colour_depth_)) {
    throw std::runtime_error("cannot write " + base + "_depth_colour.png");
  }
}

void FrameDump::writeTruth(int frame, const QJsonObject& truth) {
  writeJson(dir_ / (frameName("truth", frame) + ".json"), truth);
}

void FrameDump::writeSummary(const QJsonObject& summary) {
  writeJson(dir_ / "summary.json", summary);
}

}  // namespace handover::sim
