#include "engine/task/workcell.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <stdexcept>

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
  QFile f(QString::fromStdString(file.string()));
  if (!f.open(QIODevice::ReadOnly))
    fail(file, QStringLiteral("file"), QStringLiteral("cannot be read"));
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
  if (doc.isNull())
    fail(file, QStringLiteral("offset %1").arg(error.offset), error.errorString());
  const QJsonValue v = doc.object().value(QLatin1String(key));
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
  const auto places_file = dir / "places.json";
  const QJsonArray places = readArray(places_file, "places");
  for (qsizetype i = 0; i < places.size(); ++i) {
    const QJsonObject o = places[i].toObject();
    const QString where = QStringLiteral("places[%1]").arg(i);
    if (!o.value("id").isDouble() || !o.value("name").isString())
      fail(places_file, where, QStringLiteral("needs a numeric id and a name"));
    PlaceInfo place;
    place.id = o.value("id").toInt();
    place.name = o.value("name").toString().toStdString();
    place.p_world = vector3(places_file, where + ".position_m", o.value("position_m"), 3);
    place.description = o.value("description").toString().toStdString();
    cell.places.push_back(std::move(place));
  }
  return cell;
}

Workcell loadWorkcell() {
  return loadWorkcell(resourceDir());
}

}  // namespace handover::task
