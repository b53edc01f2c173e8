// handover-object-db: computes the surface detector's object database (000 §3A) from images.
//
//   handover-object-db --images DIR --out DIR
//
// DIR/images.yml lists the images (id, name, face, file, width_m, height_m, optional radius_m
// for a cylinder's label; face "label" with margin_px: a cylinder's whole side unwrapped, see
// ObjectDatabase::addCylinderLabel; "plain": 1 for an untextured object's view, kept for its
// size and colour only, see ObjectDatabase::addPlainImage), and optionally
// "reference_surface" {file}: the workcell's table top under the same light (the colours' white
// reference), as the simulator's handover-object-images writes them or as anyone may for
// photographs. Engine-only: no sim.

#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

#include "engine/vision/surface/object_database.h"

namespace fs = std::filesystem;
using handover::vision::ObjectDatabase;

int main(int argc, char** argv) {
  fs::path images, out;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--images" && i + 1 < argc) {
      images = argv[++i];
    } else if (arg == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::cerr << "usage: handover-object-db --images DIR --out DIR\n";
      return 2;
    }
  }
  if (images.empty() || out.empty()) {
    std::cerr << "usage: handover-object-db --images DIR --out DIR\n";
    return 2;
  }
  try {
    const fs::path list = images / "images.yml";
    if (!fs::is_regular_file(list))
      throw std::runtime_error(list.string() + ": not found");
    cv::FileStorage in(list.string(), cv::FileStorage::READ);
    const cv::FileNode entries = in["images"];
    if (!entries.isSeq() || entries.size() == 0)
      throw std::runtime_error(list.string() + ": 'images' is missing or empty");
    ObjectDatabase db;
    // Image paths in the database are relative to the database folder.
    const fs::path rel = fs::relative(images, out);
    for (const cv::FileNode& e : entries) {
      const std::string file = static_cast<std::string>(e["file"]);
      const cv::Mat bgr = cv::imread((images / file).string(), cv::IMREAD_COLOR);
      if (bgr.empty())
        throw std::runtime_error((images / file).string() + ": cannot read image");
      const double radius_m = e["radius_m"].empty() ? 0.0 : static_cast<double>(e["radius_m"]);
      const bool plain = !e["plain"].empty() && static_cast<int>(e["plain"]) != 0;
      if (plain) {
        db.addPlainImage(static_cast<int>(e["id"]), static_cast<std::string>(e["name"]),
                         static_cast<std::string>(e["face"]), bgr,
                         static_cast<double>(e["width_m"]), static_cast<double>(e["height_m"]),
                         (rel / file).string(), radius_m);
      } else if (static_cast<std::string>(e["face"]) == "label") {
        if (radius_m <= 0.0 || e["margin_px"].empty())
          throw std::runtime_error((images / file).string() +
                                   ": a label needs radius_m > 0 and margin_px");
        db.addCylinderLabel(static_cast<int>(e["id"]), static_cast<std::string>(e["name"]), bgr,
                            radius_m, static_cast<double>(e["height_m"]),
                            static_cast<int>(e["margin_px"]), (rel / file).string());
      } else {
        db.addImage(static_cast<int>(e["id"]), static_cast<std::string>(e["name"]),
                    static_cast<std::string>(e["face"]), bgr, static_cast<double>(e["width_m"]),
                    static_cast<double>(e["height_m"]), {}, (rel / file).string(), radius_m);
      }
      const auto& entry = *db.find(std::to_string(static_cast<int>(e["id"])));
      const cv::Vec3f& c = entry.views.back().median_bgr;
      std::cout << file << ": " << entry.views.back().keypoints_px.size()
                << " SIFT features, median BGR " << c[0] << " " << c[1] << " " << c[2] << "\n";
    }
    if (const cv::FileNode surface = in["reference_surface"]; !surface.empty()) {
      const std::string file = static_cast<std::string>(surface["file"]);
      const cv::Mat bgr = cv::imread((images / file).string(), cv::IMREAD_COLOR);
      if (bgr.empty())
        throw std::runtime_error((images / file).string() + ": cannot read image");
      db.setReferenceSurface(bgr, (rel / file).string());
      const cv::Vec3f& c = *db.referenceSurfaceBgr();
      std::cout << file << ": reference surface, median BGR " << c[0] << " " << c[1] << " " << c[2]
                << "\n";
    }
    for (const auto& entry : db.entries())
      if (!entry.solid)
        std::cout << "warning: " << entry.name
                  << " has no solid (a box needs its end and side, a cylinder its label or side)\n";
    db.save(out);
    std::cout << "wrote " << (out / ObjectDatabase::kDatabaseFile).string() << " ("
              << db.entries().size() << " objects)\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "handover-object-db: " << e.what() << "\n";
    return 1;
  }
}
