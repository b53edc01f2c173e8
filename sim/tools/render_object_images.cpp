// handover-object-images: renders every catalogue object from the simulator, face by face, as
// fronto-parallel photographs with a known metric size: the images the surface detector's
// object database (000 §3A, Fig. 6) is computed from — and the workcell's table top, the white
// reference the objects' colours are taken against (face "surface").
//
//   handover-object-images [--out DIR]      (default: <resources>/object_db/images)
//
// Writes <id>-<name>-<face>.png and images.yml (id, name, face, file, width_m, height_m,
// radius_m). A box gives three images, its top, end (object −x, the face turned toward the
// robot) and side (−y), each rectified exactly (the four corners are known); the opposite faces
// wear the same print. An upright cylinder's caps are plain, so it gets its label instead: its
// whole side unwrapped, which is the texture itself as the renderer samples it (face "label",
// radius_m and margin_px: see ObjectDatabase::addCylinderLabel); the detector solves PnP on it.
// An untextured object ("plain": 1; no print for SIFT) gives its faces as rendered — a box its
// top, end and side, a cylinder its cap ("top", the bounding square of the disc) and its side
// seen square-on ("side", 2r × height) — for its size and colour (ObjectDatabase::addPlainImage).
// "reference_surface" names the table top's image, rendered as the objects' tops are (from
// above, the same light), beside the objects' spots.

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/resources.h"
#include "sim/render/renderer.h"
#include "sim/render/textures.h"
#include "sim/scenario/object_catalog.h"
#include "sim/scenario/scenario.h"
#include "sim/world/scene_layout.h"
#include "sim/world/sim_world.h"

namespace {

using handover::RgbdFrame;
using namespace handover::sim;

constexpr double kImagePxPerM = 2400.0;  // 0.42 mm per pixel: a 6.5 cm face is 156 px.
constexpr double kFillFraction = 0.8;    // The face fills this much of the render's height.
constexpr int kLabelRows = 384;          // Unwrapped label height: the texture's rows, resampled
constexpr int kLabelMarginPx = 48;       // Seam wrap repeated on each side of the unwrapped label.

struct FaceImage {
  std::string face;
  cv::Mat bgr;
  double width_m = 0.0, height_m = 0.0;
  int margin_px = 0;
};

/// Optical camera at `eye` whose image x is `right` and image y is `down` (orthonormal).
Eigen::Isometry3d cameraWithAxes(const Eigen::Vector3d& eye, const Eigen::Vector3d& right,
                                 const Eigen::Vector3d& down) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = right.normalized();
  T.linear().col(1) = down.normalized();
  T.linear().col(2) = right.cross(down).normalized();
  T.translation() = eye;
  return T;
}

/// Warps the quadrilateral seen at `corners_world` (top-left, top-right, bottom-right,
/// bottom-left) into a width_m × height_m rectangle at kImagePxPerM.
cv::Mat rectify(const RgbdFrame& frame, const std::vector<Eigen::Vector3d>& corners_world,
                double width_m, double height_m) {
  std::vector<cv::Point2f> src, dst;
  const int w = static_cast<int>(std::lround(width_m * kImagePxPerM));
  const int h = static_cast<int>(std::lround(height_m * kImagePxPerM));
  const cv::Point2f rect[4] = {{0, 0}, {float(w), 0}, {float(w), float(h)}, {0, float(h)}};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p_camera = frame.T_world_camera.inverse() * corners_world[i];
    const Eigen::Vector2d uv = frame.intrinsics.project(p_camera);
    if (!frame.intrinsics.contains(uv))
      throw std::runtime_error("a face corner is outside the render");
    src.emplace_back(static_cast<float>(uv.x()), static_cast<float>(uv.y()));
    dst.push_back(rect[i]);
  }
  cv::Mat out;
  cv::warpPerspective(frame.bgr, out, cv::getPerspectiveTransform(src, dst), cv::Size(w, h),
                      cv::INTER_AREA);
  return out;
}

/// One face of a box, seen square-on from outside: `normal` and `up` in the object's frame; image
/// right = up × normal and image down = −up (the texture's own layout on every face,
/// sim/render/unit_meshes.cpp), so the picture reads as the texture does. Each face pair wears
/// its own print (the box net, sim/render/box_net.h).
FaceImage boxFace(SimWorld& world, const ObjectSpec& spec, const std::string& name,
                  const Eigen::Vector3d& normal, const Eigen::Vector3d& up) {
  const Eigen::Isometry3d T = world.taskObject().T_world_object();
  const Eigen::Vector3d half = spec.halfExtents();
  const Eigen::Vector3d right_o = up.cross(normal);
  const double w = 2.0 * std::abs(right_o.dot(half)), h = 2.0 * std::abs(up.dot(half));
  const Eigen::Vector3d centre_o = normal.cwiseProduct(half);
  const Eigen::Vector3d right = T.linear() * right_o, down = T.linear() * -up;
  const double distance = 525.0 * std::max(h, w * 0.75) / (kFillFraction * 480.0);
  RgbdFrame frame;
  world.renderFrom(cameraWithAxes(T * centre_o + distance * (T.linear() * normal), right, down),
                   frame);
  const Eigen::Vector3d r = 0.5 * w * right_o, u = 0.5 * h * up;
  const std::vector<Eigen::Vector3d> corners = {T * (centre_o - r + u), T * (centre_o + r + u),
                                                T * (centre_o + r - u), T * (centre_o - r - u)};
  return {name, rectify(frame, corners, w, h), w, h};
}

/// A cylinder's side unwrapped: the texture as the renderer holds it (objectPrint,
/// sim/world/sim_object.h) mapped to s = 0.5 + θ/2π
/// across and t (0 at the top) down (sim/render/unit_meshes.cpp), resized to square metric
/// pixels (the circumference 2πr across, the height down) so that SIFT sees the print with the
/// aspect it has on the object, with kLabelMarginPx columns of the wrap on each side.
FaceImage cylinderLabel(const ObjectSpec& spec) {
  const cv::Mat texture = objectPrint(spec);
  const double r = spec.size_m.x() / 2, h = spec.size_m.z();
  const double circumference = 2 * std::numbers::pi * r;
  const int cols = static_cast<int>(std::lround(kLabelRows * circumference / h));
  cv::Mat label;
  cv::resize(texture, label, {cols, kLabelRows}, 0, 0, cv::INTER_LINEAR);
  cv::Mat wrapped;
  cv::hconcat(std::vector<cv::Mat>{label.colRange(cols - kLabelMarginPx, cols), label,
                                   label.colRange(0, kLabelMarginPx)},
              wrapped);
  return {"label", wrapped, circumference, h, kLabelMarginPx};
}

/// The table top seen square-on from above, `size_m` across, centred on a spot clear of the
/// objects (kTableSpots, sim/world/sim_world.cpp) and the place markers (scene_layout.cpp).
cv::Mat tableSurface(SimWorld& world, double size_m) {
  const Eigen::Vector3d centre(0.35, 0.72, kTableTopZ);
  const double distance = 525.0 * size_m / (kFillFraction * 480.0);
  RgbdFrame frame;
  const Eigen::Vector3d right = Eigen::Vector3d::UnitX(), down = Eigen::Vector3d::UnitY();
  world.renderFrom(cameraWithAxes(centre + distance * Eigen::Vector3d::UnitZ(), right, -down),
                   frame);
  const Eigen::Vector3d r = 0.5 * size_m * right, u = 0.5 * size_m * down;
  return rectify(frame, {centre - r + u, centre + r + u, centre + r - u, centre - r - u}, size_m,
                 size_m);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::filesystem::path out = handover::resourceDir() / "object_db" / "images";
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--out" && i + 1 < argc) {
        out = argv[++i];
      } else {
        std::cerr << "usage: handover-object-images [--out DIR]\n";
        return 2;
      }
    }
    std::filesystem::create_directories(out);
    const std::vector<ObjectSpec> catalog = loadObjectCatalog();
    cv::FileStorage index((out / "images.yml").string(), cv::FileStorage::WRITE);
    if (!index.isOpened())
      throw std::runtime_error("cannot write " + (out / "images.yml").string());
    index << "format" << 1 << "images"
          << "[";
    bool surface_written = false;
    for (const ObjectSpec& spec : catalog) {
      Scenario scenario = loadScenario("natural-receiver");  // to-human: the object stands
      scenario.object = std::to_string(spec.id);             // on the table
      scenario.lighting = "normal";
      SimWorld world(scenario);
      // Fold the arm away from the table (base turned half a turn), as the vision tests do:
      // at home it stands between the camera and a cylinder's side.
      handover::Vector6d q = ArmParams{}.home_q;
      q[0] += std::numbers::pi;
      world.arm().resetJointPositions(q);
      world.stepFor(0.5);  // settle on the table
      // A box's three face pairs (opposite faces wear the same print): the top, the end facing
      // the robot (object −x: standingOnTable turns objects to face the base) and the side
      // (−y). An upright cylinder's caps are plain: only its label.
      if (!surface_written) {
        const std::string file = "surface.png";
        if (!cv::imwrite((out / file).string(), tableSurface(world, 0.1)))
          throw std::runtime_error("cannot write " + (out / file).string());
        std::cout << file << ": the table top\n";
        surface_written = true;
      }
      std::vector<FaceImage> faces;
      double radius_m = 0.0;
      if (!spec.textured) {
        // No print: the faces as rendered, for the solid's size and colour.
        const Eigen::Vector3d up_top = Eigen::Vector3d::UnitX(), up = Eigen::Vector3d::UnitZ();
        faces.push_back(boxFace(world, spec, "top", Eigen::Vector3d::UnitZ(), up_top));
        if (spec.shape == ObjectShape::Box) {
          faces.push_back(boxFace(world, spec, "end", -Eigen::Vector3d::UnitX(), up));
          faces.push_back(boxFace(world, spec, "side", -Eigen::Vector3d::UnitY(), up));
        } else {
          faces.push_back(boxFace(world, spec, "side", -Eigen::Vector3d::UnitX(), up));
          radius_m = spec.size_m.x() / 2;
        }
      } else if (spec.shape == ObjectShape::Box) {
        faces.push_back(
            boxFace(world, spec, "top", Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()));
        faces.push_back(
            boxFace(world, spec, "end", -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()));
        faces.push_back(
            boxFace(world, spec, "side", -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()));
      } else {
        faces.push_back(cylinderLabel(spec));
        radius_m = spec.size_m.x() / 2;
      }
      for (const FaceImage& face : faces) {
        const std::string file =
            std::to_string(spec.id) + "-" + spec.name + "-" + face.face + ".png";
        if (!cv::imwrite((out / file).string(), face.bgr))
          throw std::runtime_error("cannot write " + (out / file).string());
        index << "{"
              << "id" << spec.id << "name" << spec.name << "face" << face.face << "file" << file
              << "width_m" << face.width_m << "height_m" << face.height_m << "radius_m" << radius_m;
        if (face.margin_px > 0)
          index << "margin_px" << face.margin_px;
        if (!spec.textured)
          index << "plain" << 1;
        index << "}";
        std::cout << file << " " << face.bgr.cols << "x" << face.bgr.rows << " px, "
                  << face.width_m * 1000 << " x " << face.height_m * 1000 << " mm\n";
      }
    }
    index << "]";
    index << "reference_surface"
          << "{"
          << "file"
          << "surface.png"
          << "width_m" << 0.1 << "height_m" << 0.1 << "}";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "handover-object-images: " << e.what() << "\n";
    return 1;
  }
}
