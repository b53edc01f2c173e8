// The to-human pick's perception of every catalogue object (issue 18): VisionPerception's
// SurfaceObject goal on rendered frames of the object standing on the table among the others,
// from the engine's table view and views a few centimetres off it (the arm model's error), in
// every light preset at the ends of the population's light levels (sim/scenario/population.cpp:
// 0.5–1.5; dark at 1). The database (resources/object_db, built by handover-object-db from
// handover-object-images) holds every object; untextured ones are found by their solid
// (engine/vision/surface/solid_object_detector.h). Each must be
//  - found (confirmed) from the table view,
//  - the right one: its grasp point within 1.5 cm of the truth's (the near face toward the
//    robot's base, sim/link/truth_perception.cpp), never on another object,
//  - judged by 000 Eq. 4 as the catalogue has it (too wide: cereal box, flower pot, shoe box;
//    too low: the soap bar).
// Before the solid detector, the 13 untextured objects were "not in the database" (population
// 2026 with vision: 8 of 30 draws ended not_found in find-object for it).
#include <QTest>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "engine/control/gripper_model.h"
#include "engine/perception/vision_perception.h"
#include "engine/task/workcell.h"
#include "runner/vision_settings.h"
#include "sim/link/truth_perception.h"
#include "sim/scenario/object_catalog.h"
#include "tests/perception/perception_fixture.h"

using namespace handover;
using namespace handover::perception;
using vision::VisionStatus;

namespace {

VisionPerception& sharedPerception() {
  static VisionPerception p(vision::defaultObjectDbDir(), runner::shippedVisionSettings());
  return p;
}

struct Light {
  const char* preset;
  double level;
};
const Light kLights[] = {{"normal", 0.5}, {"normal", 1.5}, {"warm", 0.5}, {"warm", 1.5},
                         {"cold", 0.5},   {"cold", 1.5},   {"dark", 1.0}};

/// The engine's table view (resources/workcell.json: the tcp 0.4 m above the table at
/// tcp_xy_m, looking at look_at_xy_m) and views shifted off it; the camera rides 8 cm behind
/// the tcp, so the eye is taken there.
std::vector<Eigen::Isometry3d> tableViews() {
  const task::Workcell cell = task::loadWorkcell();
  const task::WorkcellGeometry& g = cell.geometry;
  const Eigen::Vector3d tcp(g.table_view_tcp_xy_m.x(), g.table_view_tcp_xy_m.y(),
                            g.table_top_z_m + g.table_view_above_table_m);
  const Eigen::Vector3d look(g.table_view_look_at_xy_m.x(), g.table_view_look_at_xy_m.y(),
                             g.table_top_z_m);
  const Eigen::Vector3d back = (tcp - look).normalized() * 0.08;
  std::vector<Eigen::Isometry3d> views;
  for (const Eigen::Vector3d& shift :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.03, -0.03, 0.02),
        Eigen::Vector3d(-0.03, 0.03, -0.02), Eigen::Vector3d(0.0, 0.04, 0.0)})
    views.push_back(opticalLookAt(tcp + back + shift, look + 0.5 * shift));
  return views;
}

struct Outcome {
  bool found = false;
  double grip_error_m = -1.0;
  std::optional<bool> graspable;
  std::string reason;
  double worst_colour = 0.0;  ///< Of the fitting regions: colour off over its tolerance.
  int fitting = 0;            ///< Most regions that fitted the target on one frame.
};

/// Frames of `views` (each seen three times, as the camera rests at the view) for object
/// `object_id`; the last view's percept.
Outcome look(test::VisionScene& scene, int object_id, const std::vector<Eigen::Isometry3d>& views,
             const sim::SimObject* truth_object) {
  VisionPerception& p = sharedPerception();
  p.reset();
  Request r;
  r.goal = Goal::SurfaceObject;
  r.object_id = object_id;
  Outcome o;
  int found = 0, seen = 0;
  double worst = 0.0;
  for (const Eigen::Isometry3d& T : views) {
    for (int k = 0; k < 3; ++k) {
      scene.step(1.0 / 30.0);
      test::SceneView view;
      scene.view(T, view);
      const Percept& out = p.perceive(r, view.frame);
      ++seen;
      if (std::getenv("SOLIDS_DEBUG") != nullptr) {
        const vision::SurfaceDetection& sd = p.surfaceDetectionAny();
        const Eigen::Vector3d pw = view.frame.T_world_camera * sd.p_camera_centre;
        qInfo("  frame: %s face %s at (%.3f %.3f %.3f) — %s",
              std::string(vision::statusName(out.packet.status)).c_str(), sd.face.c_str(), pw.x(),
              pw.y(), pw.z(), out.reason.c_str());
      }
      if (out.packet.status != VisionStatus::ObjectOnSurface) {
        o.reason = out.reason;
        continue;
      }
      ++found;
      o.graspable = out.graspable;
      const vision::SurfaceDetection* d = p.surfaceDetection();
      if (d != nullptr && d->solid) {
        int fitting = 0;
        for (const vision::SolidRegion& reg : p.surfaceRegions())
          if (reg.cost >= 0.0) {
            ++fitting;
            o.worst_colour = std::max(o.worst_colour, reg.colour_off / reg.colour_tol);
          }
        o.fitting = std::max(o.fitting, fitting);
      }
      if (truth_object != nullptr && out.p_camera_grasp_centre) {
        const Eigen::Vector3d p_world = view.frame.T_world_camera * *out.p_camera_grasp_centre;
        const Eigen::Vector3d p_true =
            sim::trueGraspCentre(*truth_object, truth_object->T_world_object().translation());
        worst = std::max(worst, (p_world - p_true).norm());
      }
    }
    p.reset();  // each view on its own, as a fresh look from it
  }
  // Confirmed on every view: the first two frames of a view only build the confirmation.
  o.found = found == static_cast<int>(views.size());
  o.grip_error_m = worst;
  return o;
}

}  // namespace

class TestSurfaceSolids : public QObject {
  Q_OBJECT

 private slots:
  void databaseHoldsEveryCatalogueObject();
  void everyCatalogueObjectIsFoundOnTheTableInEveryLight();
  void theTableObjectsAreNotTakenForEachOther();
};

void TestSurfaceSolids::databaseHoldsEveryCatalogueObject() {
  // A database entry per object the robot handles, each with its solid (size, shape, colour).
  const vision::ObjectDatabase db = vision::ObjectDatabase::load(vision::defaultObjectDbDir());
  QVERIFY(db.referenceSurfaceBgr().has_value());
  for (const sim::ObjectSpec& spec : sim::loadObjectCatalog()) {
    const vision::ObjectEntry* e = db.find(std::to_string(spec.id));
    QVERIFY2(e != nullptr, spec.name.c_str());
    QCOMPARE(e->name, spec.name);
    QCOMPARE(e->textured(), spec.textured);
    QVERIFY2(e->solid.has_value(), spec.name.c_str());
    QCOMPARE(e->solid->cylinder, spec.shape == sim::ObjectShape::Cylinder);
    QVERIFY2(std::abs(e->solid->size_m.z() - spec.size_m.z()) < 1e-6, spec.name.c_str());
    QVERIFY2(e->solid->hasColour(), spec.name.c_str());
  }
}

void TestSurfaceSolids::everyCatalogueObjectIsFoundOnTheTableInEveryLight() {
  const control::GripperModel gripper =
      control::loadGripperModel(control::defaultGripperModelPath());
  const std::vector<Eigen::Isometry3d> views = tableViews();
  int cases = 0, found = 0, placed = 0, judged = 0;
  std::map<std::string, int> misses;
  const char* only = std::getenv("SOLIDS_ONLY");  // one object (diagnostics)
  for (const sim::ObjectSpec& spec : sim::loadObjectCatalog()) {
    if (only != nullptr && spec.name != only)
      continue;
    for (const Light& light : kLights) {
      test::VisionSceneOptions o;
      o.scenario = "natural-receiver";  // to-human: the object stands on the table
      o.object = spec.name;
      o.lighting = light.preset;
      o.light_level = light.level;
      o.settle_s = 0.5;
      test::VisionScene scene(o);
      const Outcome out = look(scene, spec.id, views, &scene.world().taskObject());
      ++cases;
      const double width = std::min(spec.size_m.x(), spec.size_m.y());
      const bool graspable =
          width < gripper.grip_width_m && spec.size_m.z() > gripper.grip_height_m;
      const bool ok_place = out.found && out.grip_error_m < 0.015;
      const bool ok_judged = out.found && out.graspable && *out.graspable == graspable;
      found += out.found;
      placed += ok_place;
      judged += ok_judged;
      qInfo(
          "%-18s %-6s %.1f: %s, grip %5.1f mm off, colour %.2f of its tolerance, %d fit, "
          "Eq. 4 %s (catalogue %s)%s%s",
          spec.name.c_str(), light.preset, light.level, out.found ? "found" : "MISSED",
          out.grip_error_m * 1000, out.worst_colour, out.fitting,
          out.graspable ? (*out.graspable ? "graspable" : "not graspable") : "?",
          graspable ? "graspable" : "not graspable", out.found ? "" : " — ",
          out.found ? "" : out.reason.c_str());
      if (!ok_place || !ok_judged)
        ++misses[spec.name];
    }
  }
  qInfo("found %d of %d, grip within 15 mm %d, Eq. 4 right %d", found, cases, placed, judged);
  for (const auto& [name, n] : misses)
    qInfo("  %s: %d", name.c_str(), n);
  if (only != nullptr)
    return;
  QCOMPARE(found, cases);
  QCOMPARE(placed, cases);
  QCOMPARE(judged, cases);
}

void TestSurfaceSolids::theTableObjectsAreNotTakenForEachOther() {
  // Every object on the table asked for by its id is found at its own place; an object that is
  // not on the table is not found at all (natural-receiver's table: the task object and four
  // others, sim/world/sim_world.cpp), in normal light and in the dark.
  const std::vector<Eigen::Isometry3d> views = tableViews();
  const std::vector<sim::ObjectSpec> catalog = sim::loadObjectCatalog();
  int asked = 0, right = 0;
  for (const char* task_object : {"cyan-cup", "purple-box", "white-pill-bottle"}) {
    for (const char* lighting : {"normal", "dark"}) {
      test::VisionSceneOptions o;
      o.scenario = "natural-receiver";
      o.object = task_object;
      o.lighting = lighting;
      o.settle_s = 0.5;
      test::VisionScene scene(o);
      for (const sim::ObjectSpec& spec : catalog) {
        const sim::SimObject* on_table = nullptr;
        for (const auto& obj : scene.world().objects())
          if (obj->spec().id == spec.id)
            on_table = obj.get();
        // Only those in the table view's sight are asked for by where they are.
        const Outcome out = look(scene, spec.id, {views.front()}, on_table);
        ++asked;
        bool ok = false;
        if (on_table == nullptr)
          ok = !out.found;  // not there: never another object instead
        else
          ok = !out.found || out.grip_error_m < 0.015;  // (may be out of sight; never elsewhere)
        right += ok;
        if (!ok || (on_table != nullptr && !out.found))
          qInfo("task %s, %s: asked for %s (%s): %s, %.1f mm off — %s", task_object, lighting,
                spec.name.c_str(), on_table ? "on the table" : "absent",
                out.found ? "found" : "not found", out.grip_error_m * 1000, out.reason.c_str());
        if (std::string(task_object) == spec.name)
          QVERIFY2(out.found, spec.name.c_str());
      }
    }
  }
  qInfo("asked %d, right %d", asked, right);
  QCOMPARE(right, asked);
}

QTEST_GUILESS_MAIN(TestSurfaceSolids)
#include "test_surface_solids.moc"
