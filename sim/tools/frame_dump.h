#pragma once
// Writes camera frames and ground truth to a folder so anyone can look at what a camera saw:
// <dir>/<camera>_<frame>_rgb.png, _depth.png (16-bit, mm, 0 = none), _depth_colour.png, and
// <dir>/truth_<frame>.json.

#include <QJsonObject>
#include <filesystem>
#include <string_view>

#include "engine/robot/rgbd_frame.h"

namespace handover::sim {

class FrameDump {
 public:
  /// Creates the folder; throws std::runtime_error naming it when that fails.
  explicit FrameDump(std::filesystem::path dir);
  void write(std::string_view camera, int frame, const RgbdFrame& rgbd);
  void writeTruth(int frame, const QJsonObject& truth);
  /// Written last, so a complete summary means a complete dump.
  void writeSummary(const QJsonObject& summary);
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  cv::Mat colour_depth_;
};

}  // namespace handover::sim
