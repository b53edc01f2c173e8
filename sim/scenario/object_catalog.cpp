#include "sim/scenario/object_catalog.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <set>

#include "sim/scenario/strict_json.h"

namespace handover::sim {

namespace {

constexpr double kGravity = 9.81;

bool isLowerDashName(std::string_view s) {
  if (s.empty() || s.front() == '-' || s.back() == '-')
    return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

ObjectSpec parseObject(json::Node& n) {
  ObjectSpec o;
  o.id = n.integer("id", 1, 9999);
  o.name = n.string("name");
  if (!isLowerDashName(o.name))
    n.failExpected("name", "a lower-case-dashes name");
  o.shape = n.choice<ObjectShape>("shape",
                                  {{"box", ObjectShape::Box}, {"cylinder", ObjectShape::Cylinder}});
  // 1 cm … 40 cm covers everything a hand can carry and keeps the physics sane.
  const json::Range size_range = json::Range::between(0.01, 0.40);
  if (o.shape == ObjectShape::Box) {
    o.size_m = n.vector3("size_m", size_range);
  } else {
    const std::vector<double> dh = n.numbers("size_m", 2, size_range);
    o.size_m = {dh[0], dh[0], dh[1]};
  }
  o.mass_kg = n.number("mass_kg", json::Range::between(0.05, 1.0));
  o.friction = n.number("friction", json::Range::between(0.3, 1.5));
  if (o.friction * 2.0 * kReferenceGripForce_n < kGripSafetyFactor * o.mass_kg * kGravity) {
    n.fail("friction", "too low for a " + std::to_string(kReferenceGripForce_n) +
                           " N two-finger grip to hold " + std::to_string(o.mass_kg) + " kg");
  }
  o.textured = n.boolean("textured");
  if (o.textured)
    o.texture_seed = n.unsignedInteger("texture_seed", UINT64_MAX);
  o.colour_rgb = n.colour("colour_rgb");
  n.has("comment");  // free text for the reader of the file
  n.finish();
  return o;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace

std::vector<ObjectSpec> loadObjectCatalog(const std::filesystem::path& file) {
  json::Node root(json::readDocument(file), file.string(), "");
  if (root.integer("format", 1, 1) != 1)
    root.failExpected("format", "1");
  std::vector<ObjectSpec> catalog;
  std::set<int> ids;
  std::set<std::string> names;
  for (json::Node& n : root.objects("objects")) {
    ObjectSpec o = parseObject(n);
    if (!ids.insert(o.id).second)
      n.fail("id", "duplicate id " + std::to_string(o.id));
    if (!names.insert(o.name).second)
      n.fail("name", "duplicate name \"" + o.name + "\"");
    catalog.push_back(std::move(o));
  }
  if (catalog.empty())
    root.fail("objects", "expected at least one object");
  root.finish();
  return catalog;
}

const ObjectSpec* findObject(const std::vector<ObjectSpec>& catalog, std::string_view id_or_name) {
  const bool digits =
      !id_or_name.empty() && std::all_of(id_or_name.begin(), id_or_name.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      });
  if (digits) {
    int id = 0;
    const auto [end, ec] =
        std::from_chars(id_or_name.data(), id_or_name.data() + id_or_name.size(), id);
    if (ec != std::errc{} || end != id_or_name.data() + id_or_name.size())
      return nullptr;
    for (const ObjectSpec& o : catalog) {
      if (o.id == id)
        return &o;
    }
    return nullptr;
  }
  for (const ObjectSpec& o : catalog) {
    if (equalsIgnoringCase(o.name, id_or_name))
      return &o;
  }
  return nullptr;
}

}  // namespace handover::sim
