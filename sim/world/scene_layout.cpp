#include "sim/world/scene_layout.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>

namespace handover::sim {
namespace {

const std::array<Place, 3> kPlaces{{
    {1, "table-spot", {0.45, 0.55, kTableTopZ}, "marked spot on the side table"},
    {2, "workspace", {0.20, 0.62, kTableTopZ}, "free workspace at the back of the table"},
    {3, "conveyor", {0.30, -0.65, kConveyorTopZ}, "conveyor belt on the robot's right"},
}};

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) ==
           std::tolower(static_cast<unsigned char>(y));
  });
}

}  // namespace

std::span<const Place> places() {
  return kPlaces;
}

const Place* findPlace(std::string_view id_or_name) {
  int id = 0;
  const auto [end, ec] =
      std::from_chars(id_or_name.data(), id_or_name.data() + id_or_name.size(), id);
  const bool is_id = ec == std::errc{} && end == id_or_name.data() + id_or_name.size();
  for (const Place& p : kPlaces) {
    if (is_id ? p.id == id : equalsIgnoreCase(p.name, id_or_name))
      return &p;
  }
  return nullptr;
}

}  // namespace handover::sim
