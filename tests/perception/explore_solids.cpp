// Exploration aid, not a test: what the solid detector (engine/vision/surface/
// solid_object_detector.h) measures of every catalogue object standing on the table, from the
// engine's table view, per light: height, footprint, fill and colour against the database's,
// for the region under the object's true centre. One line per object and light; the spread of
// the errors is what the detector's tolerances are set from.
//
//   explore_solids [object ...]      (default: every catalogue object)
#include <cstdio>
#include <string>
#include <vector>

#include "engine/task/workcell.h"
#include "engine/vision/frame_check.h"
#include "engine/vision/surface/object_database.h"
#include "engine/vision/surface/resource_dir.h"
#include "engine/vision/surface/solid_object_detector.h"
#include "sim/scenario/object_catalog.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;

int main(int argc, char** argv) {
  const vision::ObjectDatabase db = vision::ObjectDatabase::load(vision::defaultObjectDbDir());
  const task::WorkcellGeometry g = task::loadWorkcell().geometry;
  const Eigen::Vector3d tcp(g.table_view_tcp_xy_m.x(), g.table_view_tcp_xy_m.y(),
                            g.table_top_z_m + g.table_view_above_table_m);
  const Eigen::Vector3d look(g.table_view_look_at_xy_m.x(), g.table_view_look_at_xy_m.y(),
                             g.table_top_z_m);
  const Eigen::Isometry3d T = opticalLookAt(tcp + (tcp - look).normalized() * 0.08, look);
  std::vector<std::string> only(argv + 1, argv + argc);
  struct Light {
    const char* preset;
    double level;
  };
  const Light lights[] = {{"normal", 0.5}, {"normal", 1.0}, {"normal", 1.5}, {"warm", 0.5},
                          {"warm", 1.5},   {"cold", 0.5},   {"cold", 1.5},   {"dark", 1.0}};
  std::printf("%-18s %-6s %4s | %6s %6s %6s | %5s %5s | %6s %6s | %s\n", "object", "light", "lvl",
              "dh mm", "dl mm", "ds mm", "fill", "want", "colour", "tol", "table");
  for (const sim::ObjectSpec& spec : sim::loadObjectCatalog()) {
    if (!only.empty() && std::find(only.begin(), only.end(), spec.name) == only.end())
      continue;
    const vision::ObjectEntry* e = db.find(std::to_string(spec.id));
    const auto target = e ? vision::solidTargetOf(*e, db) : std::nullopt;
    if (!target) {
      std::printf("%-18s: no solid in the database\n", spec.name.c_str());
      continue;
    }
    for (const Light& light : lights) {
      test::VisionSceneOptions o;
      o.scenario = "natural-receiver";
      o.object = spec.name;
      o.lighting = light.preset;
      o.light_level = light.level;
      o.settle_s = 0.5;
      test::VisionScene scene(o);
      test::SceneView view;
      scene.view(T, view);
      cv::Mat1f depth;
      vision::sanitizeDepth(view.frame.depth_m, depth);
      vision::SolidWorkspace ws;
      vision::SurfaceDetection d;
      vision::detectSolid(view.frame, depth, *target, vision::SolidParams{}, ws, d);
      // The region under the object's true top centre.
      const Eigen::Vector3d top =
          scene.taskObjectCentre() + Eigen::Vector3d(0, 0, spec.size_m.z() / 2 - 0.005);
      const Eigen::Vector2d uv = view.frame.intrinsics.project(T.inverse() * top);
      const vision::SolidRegion* r = nullptr;
      for (const vision::SolidRegion& reg : ws.regions)
        if (reg.box_px.contains(cv::Point(static_cast<int>(uv.x()), static_cast<int>(uv.y()))))
          r = &reg;
      if (r == nullptr) {
        std::printf("%-18s %-6s %4.1f | no region at the object (%zu regions; %s)\n",
                    spec.name.c_str(), light.preset, light.level, ws.regions.size(),
                    d.reason.c_str());
        continue;
      }
      std::printf("%-18s %-6s %4.1f | %6.1f %6.1f %6.1f | %5.2f %5.2f | %6.3f %6.3f | %5.1f %s%s\n",
                  spec.name.c_str(), light.preset, light.level,
                  (r->top_m - target->height_m) * 1000,
                  (r->long_side_m - target->long_side_m) * 1000,
                  (r->short_side_m - target->short_side_m) * 1000, r->fill,
                  target->cylinder ? 0.785 : 1.0, r->colour_off, r->colour_tol, r->table_level,
                  d.packet.status == vision::VisionStatus::ObjectOnSurface ? "found" : "MISSED ",
                  r->why.c_str());
    }
  }
}
