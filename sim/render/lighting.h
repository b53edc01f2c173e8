#pragma once
// Scene lighting presets: one ambient term plus one directional key light, chosen per scenario.

#include <Eigen/Geometry>
#include <optional>
#include <string_view>

namespace handover::sim {

enum class LightingPreset { Normal, Dark, Warm, Cold };

/// "normal", "dark", "warm", "cold" (exact, lower case); nullopt otherwise.
std::optional<LightingPreset> parseLightingPreset(std::string_view name);
std::string_view toString(LightingPreset preset);

/// Colours are display-referred 0..1 multipliers of the albedo (the renderer does no sRGB
/// conversion, so a photograph under white light 1.0 keeps its look).
struct Lighting {
  Eigen::Vector3f ambient_rgb{0.45f, 0.45f, 0.45f};
  Eigen::Vector3f key_rgb{0.65f, 0.65f, 0.65f};
  /// Direction the key light travels (from the lamp into the scene), world frame; need not be
  /// normalised. Default: from above and behind a robot looking along +x, so a person facing the
  /// robot is lit at ~0.8 and the face detector sees contrast.
  Eigen::Vector3d key_direction_world{0.55, 0.25, -0.8};
  /// What pixels with nothing drawn show (a far, unlit room).
  Eigen::Vector3f background_rgb{0.25f, 0.25f, 0.27f};
};

Lighting lightingFor(LightingPreset preset);

/// `light` with every source (and the background) `level` times as bright: the intensities
/// between and beyond the presets (a dim lamp, a sunny window). Colour balance is kept.
Lighting scaled(Lighting light, float level);

}  // namespace handover::sim
