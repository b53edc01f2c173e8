#include "runner/csv_recorder.h"

#include <QDir>
#include <QSaveFile>
#include <cstdio>
#include <stdexcept>

#include "engine/safety/trip.h"

namespace handover::runner {

const char* CsvRecorder::header() {
  return "t_s,phase,visual_error_x_m,visual_error_y_m,zone,vision_status,target_seen,"
         "tcp_x_m,tcp_y_m,tcp_z_m,target_x_m,target_y_m,target_z_m,goal_x_m,goal_y_m,goal_z_m,"
         "force_x_n,force_y_n,force_z_n,gripper_width_m,gripper_force_n,speed_scale,"
         "body_distance_m,safety_trip\n";
}

CsvRecorder::CsvRecorder() {
  text_.reserve(1 << 20);
  text_.append(header());
}

void CsvRecorder::add(const task::EngineTelemetry& r) {
  char line[512];
  const int n =
      std::snprintf(line, sizeof line,
                    "%.4f,%s,%.5f,%.5f,%d,%s,%d,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.3f,%"
                    ".3f,%.3f,%.5f,%.3f,%.3f,"
                    "%.4f,%s\n",
                    r.stamp_s, r.phase, r.visual_error_m.x(), r.visual_error_m.y(), r.zone,
                    std::string(vision::statusName(r.vision_status)).c_str(), r.target_seen ? 1 : 0,
                    r.p_world_tcp.x(), r.p_world_tcp.y(), r.p_world_tcp.z(), r.p_world_target.x(),
                    r.p_world_target.y(), r.p_world_target.z(), r.p_world_goal.x(),
                    r.p_world_goal.y(), r.p_world_goal.z(), r.f_ext_world.x(), r.f_ext_world.y(),
                    r.f_ext_world.z(), r.gripper_width_m, r.gripper_force_n, r.speed_scale,
                    r.body_distance_m, std::string(safety::tripName(r.trip)).c_str());
  text_.append(line, n);
  ++rows_;
}

void CsvRecorder::save(const std::filesystem::path& dir) const {
  std::filesystem::create_directories(dir);
  const QString path = QString::fromStdString((dir / "timeseries.csv").string());
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(text_) != text_.size() || !file.commit())
    throw std::runtime_error(path.toStdString() +
                             ": cannot be written: " + file.errorString().toStdString());
}

}  // namespace handover::runner
