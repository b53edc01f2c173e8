#include "engine/task/workcell.h"

#include <QJsonArray>
#include <QJsonObject>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <stdexcept>

#include "engine/control/strict_json.h"
#include "engine/resources.h"

namespace handover::task {
namespace {

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) ==
           std::tolower(static_cast<unsigned char>(y));
  });
}

std::optional<int> asId(std::string_view text) {
  int id = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (ec != std::errc{} || end != text.data() + text.size())
    return std::nullopt;
  return id;
}

template <class T>
const T* findByIdOrName(const std::vector<T>& items, std::string_view id_or_name) {
  const std::optional<int> id = asId(id_or_name);
  for (const T& item : items)
    if (id ? item.id == *id : equalsIgnoreCase(item.name, id_or_name))
      return &item;
  return nullptr;
}

[[noreturn]] void fail(const std::filesystem::path& file, const QString& where,
                       const QString& what) {
  throw std::runtime_error(QStringLiteral("%1: %2: %3")
                               .arg(QString::fromStdString(file.string()), where, what)
                               .toStdString());
}

QJsonArray readArray(const std::filesystem::path& file, const char* key) {
  const QJsonObject doc = control::readJsonObject(file, "object database");
  const QJsonValue v = doc.value(QLatin1String(key));
  if (!v.isArray())
    fail(file, QLatin1String(key), QStringLiteral("missing or not an array"));
  return v.toArray();
}

Eigen::Vector3d vector3(const std::filesystem::path& file, const QString& where,
                        const QJsonValue& v, int min_size) {
  const QJsonArray a = v.toArray();
  if (!v.isArray() || a.size() < min_size || a.size() > 3)
    fail(file, where, QStringLiteral("must be an array of %1 to 3 numbers").arg(min_size));
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int i = 0; i < a.size(); ++i) {
    if (!a[i].isDouble())
      fail(file, where, QStringLiteral("element %1 is not a number").arg(i));
    out(i) = a[i].toDouble();
  }
  return out;
}

Eigen::Vector2d vector2(control::StrictObject& o, const char* key) {
  const QJsonValue v = o.value(key);
  const QJsonArray a = v.toArray();
  if (!v.isArray() || a.size() != 2 || !a[0].isDouble() || !a[1].isDouble())
    o.fail(key, "must be an array of 2 numbers");
  return {a[0].toDouble(), a[1].toDouble()};
}

void checkReach(control::StrictObject& o, const WorkcellGeometry& g, const std::string& field,
                const Eigen::Vector3d& p_world) {
  if ((p_world - g.reach_shoulder_m).norm() > g.reach_max_radius_m)
    o.fail(field, "lies beyond the robot's reach (reach.max_radius_m from reach.shoulder_m)");
}

WorkcellGeometry readWorkcellFile(const std::filesystem::path& file,
                                  std::vector<PlaceInfo>& places) {
  control::StrictObject root(control::readJsonObject(file, "workcell"), file.string(), "");
  (void)root.number("format");
  (void)root.string("comment");
  (void)root.string("units");
  WorkcellGeometry g;
  control::StrictObject table = root.object("table");
  g.table_top_z_m = table.number("top_z_m");
  g.table_footprint_m =
      Eigen::AlignedBox2d(vector2(table, "footprint_min_m"), vector2(table, "footprint_max_m"));
  table.rejectUnknown();
  const QJsonArray boxes = root.array("static_boxes");
  for (int i = 0; i < boxes.size(); ++i) {
    control::StrictObject box = root.element(boxes, "static_boxes", i);
    (void)box.string("name");
    g.static_boxes_m.emplace_back(box.vector<3>("min_m"), box.vector<3>("max_m"));
    box.rejectUnknown();
  }
  control::StrictObject view = root.object("table_view");
  g.table_view_tcp_xy_m = vector2(view, "tcp_xy_m");
  g.table_view_above_table_m = view.number("above_table_m");
  g.table_view_look_at_xy_m = vector2(view, "look_at_xy_m");
  view.rejectUnknown();
  g.watch_tcp_m = root.vector<3>("watch_tcp_m");
  g.receiver_watch_z_m = root.number("receiver_watch_z_m");
  g.lowest_track_tcp_z_m = root.number("lowest_track_tcp_z_m");
  g.handover_waypoint_m = root.vector<3>("handover_waypoint_m");
  g.home_raise_m = root.number("home_raise_m");
  g.lift_from_table_m = root.number("lift_from_table_m");
  control::StrictObject reach = root.object("reach");
  g.reach_shoulder_m = reach.vector<3>("shoulder_m");
  g.reach_max_radius_m = reach.number("max_radius_m");
  reach.rejectUnknown();
  const QJsonArray places_json = root.array("places");
  for (int i = 0; i < places_json.size(); ++i) {
    control::StrictObject o = root.element(places_json, "places", i);
    PlaceInfo place;
    place.id = static_cast<int>(o.number("id"));
    place.name = o.string("name");
    place.p_world = o.vector<3>("position_m");
    place.description = o.string("description");
    o.rejectUnknown();
    checkReach(root, g, "places[" + std::to_string(i) + "].position_m", place.p_world);
    places.push_back(std::move(place));
  }
  root.rejectUnknown();
  checkReach(root, g, "watch_tcp_m", g.watch_tcp_m);
  checkReach(root, g, "handover_waypoint_m", g.handover_waypoint_m);
  checkReach(root, g, "table_view.tcp_xy_m",
             {g.table_view_tcp_xy_m.x(), g.table_view_tcp_xy_m.y(),
              g.table_top_z_m + g.table_view_above_table_m});
  return g;
}

}  // namespace

const char* taskKindName(TaskKind kind) {
  return kind == TaskKind::ToHuman ? "to-human" : "from-human";
}

const ObjectInfo* Workcell::findObject(std::string_view id_or_name) const {
  return findByIdOrName(objects, id_or_name);
}

const PlaceInfo* Workcell::findPlace(std::string_view id_or_name) const {
  return findByIdOrName(places, id_or_name);
}

Workcell loadWorkcell(const std::filesystem::path& dir) {
  Workcell cell;
  const auto objects_file = dir / "objects.json";
  const QJsonArray objects = readArray(objects_file, "objects");
  for (qsizetype i = 0; i < objects.size(); ++i) {
    const QJsonObject o = objects[i].toObject();
    const QString where = QStringLiteral("objects[%1]").arg(i);
    ObjectInfo info;
    if (!o.value("id").isDouble() || !o.value("name").isString())
      fail(objects_file, where, QStringLiteral("needs a numeric id and a name"));
    info.id = o.value("id").toInt();
    info.name = o.value("name").toString().toStdString();
    const bool cylinder = o.value("shape").toString() == QLatin1String("cylinder");
    const Eigen::Vector3d size =
        vector3(objects_file, where + ".size_m", o.value("size_m"), cylinder ? 2 : 3);
    info.size_m = cylinder ? Eigen::Vector3d(size.x(), size.x(), size.y()) : size;
    info.mass_kg = o.value("mass_kg").toDouble();
    info.textured = o.value("textured").toBool();
    info.shape = cylinder ? "cylinder" : "box";
    if (o.contains(QLatin1String("colour_rgb")))
      info.colour_rgb = vector3(objects_file, where + ".colour_rgb", o.value("colour_rgb"), 3)
                            .cwiseMax(0.0)
                            .cwiseMin(1.0);
    cell.objects.push_back(std::move(info));
  }
  cell.geometry = readWorkcellFile(dir / "workcell.json", cell.places);
  return cell;
}

Workcell loadWorkcell() {
  return loadWorkcell(resourceDir());
}

}  // namespace handover::task
