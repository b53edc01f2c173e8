// Debugging aid, not a test: one episode as runner/episode.cpp runs it in `--perception vision`,
// with VisionPerception wrapped so that every frame the engine sees is compared with the
// simulator's truth. Per frame (stdout, one line): goal, p_world_expected, the detector the
// target came from, the target against the true object and palm, and the nearest body point
// with the true label under it. Frames where the target is far from the truth or the body
// point lies on the hand, forearm or object are saved with overlays under the output folder.
//
//   replay_vision_episode <scenario> [out_dir] [max_s]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "engine/control/arm_model.h"
#include "engine/perception/vision_perception.h"
#include "engine/task/engine.h"
#include "engine/task/workcell.h"
#include "runner/vision_settings.h"
#include "sim/link/sim_robot_link.h"
#include "sim/scenario/scenario.h"
#include "sim/world/sim_world.h"

using namespace handover;

namespace {

const char* labelName(int l) {
  static const char* names[] = {"background", "scene",   "robot", "object", "other",
                                "hand",       "forearm", "face",  "body"};
  return l >= 0 && l < 9 ? names[l] : "?";
}

const char* goalName(perception::Goal g) {
  switch (g) {
    case perception::Goal::None:
      return "none";
    case perception::Goal::CarriedObject:
      return "carried";
    case perception::Goal::LoadFreeHand:
      return "hand";
    case perception::Goal::SurfaceObject:
      return "surface";
  }
  return "?";
}

/// VisionPerception with the truth beside it.
class ComparingPerception : public perception::Perception {
 public:
  ComparingPerception(sim::SimWorld& world, std::filesystem::path out)
      : world_(world),
        out_(std::move(out)),
        inner_(vision::defaultObjectDbDir(), runner::shippedVisionSettings()) {}

  const perception::Percept& perceive(const perception::Request& r,
                                      const CameraFrame& frame) override {
    const perception::Percept& p = inner_.perceive(r, frame);
    ++index_;
    labels_.release();
    const Eigen::Vector3d p_object = world_.taskObject().T_world_object().translation();
    const Eigen::Vector3d p_palm = world_.human().T_world_palm().translation();
    const Eigen::Vector3d p_cam = frame.T_world_camera.translation();
    if (index_ == 1 || std::getenv("REPLAY_JOINTS") != nullptr) {
      const sim::HumanBody::Joints j = world_.human().joints();
      const sim::HumanBody::ArmJoints& a =
          world_.human().activeArm() == sim::Arm::Right ? j.right : j.left;
      std::printf(
          "# joints shoulder %.3f %.3f %.3f elbow %.3f %.3f %.3f wrist %.3f %.3f %.3f "
          "hand %.3f %.3f %.3f torso %.3f %.3f %.3f\n",
          a.shoulder.x(), a.shoulder.y(), a.shoulder.z(), a.elbow.x(), a.elbow.y(), a.elbow.z(),
          a.wrist.x(), a.wrist.y(), a.wrist.z(), a.hand.x(), a.hand.y(), a.hand.z(), j.torso.x(),
          j.torso.y(), j.torso.z());
    }
    std::printf("%7.3f %-8s cam %.3f %.3f %.3f", frame.stamp_s, goalName(r.goal), p_cam.x(),
                p_cam.y(), p_cam.z());
    if (std::getenv("REPLAY_POSE") != nullptr) {  // the camera's orientation (w x y z)
      const Eigen::Quaterniond q(frame.T_world_camera.linear());
      std::printf(" q %.5f %.5f %.5f %.5f", q.w(), q.x(), q.y(), q.z());
    }
    if (r.p_world_expected)
      std::printf(" exp %.3f %.3f %.3f", r.p_world_expected->x(), r.p_world_expected->y(),
                  r.p_world_expected->z());
    bool bad = false;
    Eigen::Vector3d p_target = Eigen::Vector3d::Zero();
    if (vision::hasTarget(p.packet.status)) {
      p_target = frame.T_world_camera * p.packet.p_camera_target;
      const double e_obj = (p_target - p_object).norm(), e_palm = (p_target - p_palm).norm();
      std::printf(" | %s %s %.3f %.3f %.3f obj_err %.3f palm_err %.3f",
                  std::string(vision::statusName(p.packet.status)).c_str(), inner_.source().c_str(),
                  p_target.x(), p_target.y(), p_target.z(), e_obj, e_palm);
      bad = std::min(e_obj, e_palm) > 0.15;
    } else {
      std::printf(" | %s (%s)", std::string(vision::statusName(p.packet.status)).c_str(),
                  p.reason.c_str());
    }
    if (const vision::WristDetection* w = inner_.wristDetection();
        w != nullptr && vision::hasTarget(w->packet.status)) {
      const Eigen::Vector3d pw = frame.T_world_camera * w->packet.p_camera_target;
      std::printf(" | wrist %s %.3f %.3f %.3f",
                  std::string(vision::statusName(w->packet.status)).c_str(), pw.x(), pw.y(),
                  pw.z());
    }
    // SF_hand's cue against the truth: the fraction of its closing area the true hand covers.
    const perception::FingersInGraspArea& fg = inner_.fingersCheck();
    if (fg.known) {
      if (labels_.empty())
        world_.renderLabels(frame.intrinsics, frame.T_world_camera, labels_);
      int true_hand = 0;
      for (int v = fg.area_px.y; v < fg.area_px.y + fg.area_px.height; ++v)
        for (int u = fg.area_px.x; u < fg.area_px.x + fg.area_px.width; ++u)
          true_hand +=
              labels_.at<unsigned char>(v, u) == static_cast<unsigned char>(sim::SceneLabel::Hand);
      std::printf(" | fingers %d cover %.2f (true hand %.2f)%s %.3f", fg.fingers, fg.cover_fraction,
                  static_cast<double>(true_hand) / std::max(1, fg.area_px.area()),
                  p.fingers_in_grasp_area ? " reported" : " off-target", fg.offset_m);
      bad = bad || fg.fingers;
    }
    int body_label = -1;
    const bool check = p.p_world_nearest_body.has_value() && (bad || index_ % 3 == 0);
    if ((check || bad) && labels_.empty())
      world_.renderLabels(frame.intrinsics, frame.T_world_camera, labels_);
    if (p.p_world_nearest_body) {
      const Eigen::Vector3d pb = *p.p_world_nearest_body;
      std::printf(" | body %.3f %.3f %.3f d %.3f r %.3f", pb.x(), pb.y(), pb.z(),
                  (pb - p_cam).norm(), pb.head<2>().norm());
      if (check) {
        const Eigen::Vector2d uv = frame.intrinsics.project(frame.T_world_camera.inverse() * pb);
        const int u = static_cast<int>(uv.x()), v = static_cast<int>(uv.y());
        if (u >= 0 && v >= 0 && u < labels_.cols && v < labels_.rows)
          body_label = labels_.at<unsigned char>(v, u);
        std::printf(" on %s", labelName(body_label));
        for (const auto& c : inner_.excludedCylinders())
          std::printf(" [cyl %.2f %.2f %.2f -> %.2f %.2f %.2f]", c.p_world_begin.x(),
                      c.p_world_begin.y(), c.p_world_begin.z(), c.p_world_end.x(),
                      c.p_world_end.y(), c.p_world_end.z());
        for (const auto& z : inner_.zoneCentres())
          std::printf(" [zone %.2f %.2f %.2f]", z.x(), z.y(), z.z());
        const auto l = static_cast<sim::SceneLabel>(body_label);
        bad = bad || l == sim::SceneLabel::Hand || l == sim::SceneLabel::Forearm ||
              l == sim::SceneLabel::TaskObject;
      }
    }
    std::printf("\n");
    // REPLAY_SAVE_FROM=t: every frame from t s on is saved too.
    const char* save_from = std::getenv("REPLAY_SAVE_FROM");
    const bool save_all = save_from != nullptr && frame.stamp_s >= std::atof(save_from);
    if (save_all && labels_.empty())
      world_.renderLabels(frame.intrinsics, frame.T_world_camera, labels_);
    if ((bad || save_all) && saved_ < 60 && !labels_.empty() && !frame.bgr.empty()) {
      ++saved_;
      cv::Mat img = frame.bgr.clone();
      if (const vision::WristDetection* w = inner_.wristDetection()) {
        img.setTo(cv::Scalar(255, 0, 0), w->forearm_mask);
        img.setTo(cv::Scalar(0, 255, 255), w->hand_mask);
        img.setTo(cv::Scalar(255, 0, 255), w->object_mask);
      }
      const auto mark = [&](const Eigen::Vector3d& pw, const cv::Scalar& c) {
        const Eigen::Vector3d pc = frame.T_world_camera.inverse() * pw;
        if (pc.z() <= 0)
          return;
        const Eigen::Vector2d uv = frame.intrinsics.project(pc);
        cv::circle(img, cv::Point(int(uv.x()), int(uv.y())), 7, c, 2);
      };
      // SF_hand's own view: below the top dimmed, in front of the face red.
      const perception::FingersWorkspace& fw = inner_.fingersWorkspace();
      for (int v = 0; fg.known && v < fw.window.height; ++v)
        for (int u = 0; u < fw.window.width; ++u) {
          const unsigned char c = fw.cls[static_cast<std::size_t>(v) * fw.window.width + u];
          cv::Vec3b& px = img.at<cv::Vec3b>(fw.window.y + v, fw.window.x + u);
          if (c == 2)
            px = cv::Vec3b(0, 0, 255);
          else if (c == 1)
            px /= 2;
        }
      if (fg.known)
        cv::rectangle(img, fg.area_px, cv::Scalar(0, 255, 0), 1);
      if (vision::hasTarget(p.packet.status))
        mark(p_target, cv::Scalar(0, 0, 255));
      if (p.p_world_nearest_body)
        mark(*p.p_world_nearest_body, cv::Scalar(0, 255, 0));
      mark(p_object, cv::Scalar(255, 255, 255));
      cv::Mat lab, d8, row;
      labels_.convertTo(lab, CV_8U, 28);
      cv::applyColorMap(lab, lab, cv::COLORMAP_JET);
      frame.depth_m.convertTo(d8, CV_8U, 255.0 / 3.0);
      cv::applyColorMap(d8, d8, cv::COLORMAP_JET);
      cv::hconcat(std::vector<cv::Mat>{img, lab, d8}, row);
      if (std::getenv("REPLAY_CROP") != nullptr) {  // 3x about the true object
        const Eigen::Vector3d pc = frame.T_world_camera.inverse() * p_object;
        const Eigen::Vector2d uv =
            pc.z() > 0 ? frame.intrinsics.project(pc) : Eigen::Vector2d(320, 240);
        const cv::Rect crop =
            cv::Rect(static_cast<int>(uv.x()) - 70, static_cast<int>(uv.y()) - 70, 140, 140) &
            cv::Rect(0, 0, img.cols, img.rows);
        std::vector<cv::Mat> parts;
        for (const cv::Mat& m : {frame.bgr, img, lab}) {
          cv::Mat big;
          cv::resize(m(crop), big, cv::Size(), 3.0, 3.0, cv::INTER_NEAREST);
          parts.push_back(big);
        }
        cv::hconcat(parts, row);
      } else {
        cv::resize(row, row, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
      }
      char name[64];
      std::snprintf(name, sizeof name, "f%05d_%.2f.png", index_, frame.stamp_s);
      cv::imwrite((out_ / name).string(), row);
    }
    std::fflush(stdout);
    return p;
  }
  void reset() override { inner_.reset(); }

 private:
  sim::SimWorld& world_;
  std::filesystem::path out_;
  perception::VisionPerception inner_;
  cv::Mat labels_;
  int index_ = 0;
  int saved_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "natural-giver";
  const std::filesystem::path out = argc > 2 ? argv[2] : "/tmp/replay";
  std::filesystem::create_directories(out);
  sim::Scenario scenario = sim::loadScenario(name);
  const task::Workcell cell = task::loadWorkcell();
  task::TaskSpec spec;
  spec.kind =
      scenario.task == sim::Task::ToHuman ? task::TaskKind::ToHuman : task::TaskKind::FromHuman;
  spec.object = *cell.findObject(scenario.object);
  spec.place = *cell.findPlace(scenario.place.empty() ? "1" : scenario.place);
  scenario.object = std::to_string(spec.object.id);
  sim::SimWorld world(scenario);
  sim::SimLinkOptions link_options;
  link_options.render_frames = true;
  sim::SimRobotLink link(world, link_options);
  ComparingPerception perception(world, out);
  task::EngineSettings settings;
  task::Engine engine(link, perception, control::loadArmModel(control::defaultArmModelPath()),
                      control::loadGripperModel(control::defaultGripperModelPath()), cell.geometry,
                      settings);
  const int steps =
      std::max(1, static_cast<int>(std::lround(settings.control_period_s / world.dt_s())));
  const double end_s = argc > 3 ? std::stod(argv[3]) : scenario.duration_s;
  while (world.time_s() < 0.2)
    link.step();
  engine.start(spec, link.now_s());
  std::string last_phase;
  while (!engine.finished() && world.time_s() < end_s) {
    for (int i = 0; i < steps; ++i)
      link.step();
    engine.update(link.now_s());
    if (last_phase != engine.phaseName()) {
      last_phase = engine.phaseName();
      std::printf("# phase %s at %.3f\n", last_phase.c_str(), world.time_s());
    }
  }
  const task::EngineOutcome& o = engine.outcome();
  std::printf("# outcome success %d failure '%s' detail '%s'\n", o.success, o.failure.c_str(),
              o.detail.c_str());
  return 0;
}
