#include "sim/render/lighting.h"

namespace handover::sim {

std::optional<LightingPreset> parseLightingPreset(std::string_view name) {
  if (name == "normal")
    return LightingPreset::Normal;
  if (name == "dark")
    return LightingPreset::Dark;
  if (name == "warm")
    return LightingPreset::Warm;
  if (name == "cold")
    return LightingPreset::Cold;
  return std::nullopt;
}

std::string_view toString(LightingPreset preset) {
  switch (preset) {
    case LightingPreset::Normal:
      return "normal";
    case LightingPreset::Dark:
      return "dark";
    case LightingPreset::Warm:
      return "warm";
    case LightingPreset::Cold:
      return "cold";
  }
  return "normal";
}

Lighting lightingFor(LightingPreset preset) {
  Lighting light;  // Normal: neutral office light.
  switch (preset) {
    case LightingPreset::Normal:
      break;
    case LightingPreset::Dark:
      // Lights off: a white surface stays below ~15/255 while the (active IR) depth is unaffected.
      light.ambient_rgb = {0.015f, 0.015f, 0.017f};
      light.key_rgb = {0.03f, 0.03f, 0.035f};
      light.background_rgb = {0.01f, 0.01f, 0.012f};
      break;
    case LightingPreset::Warm: {
      // ~2700 K incandescent lamp: blackbody sRGB ≈ (255, 169, 87) normalised to red = 1.
      const Eigen::Vector3f tint{1.0f, 0.66f, 0.34f};
      light.ambient_rgb = 0.48f * tint;
      light.key_rgb = 0.70f * tint;
      light.background_rgb = 0.28f * tint;
      break;
    }
    case LightingPreset::Cold: {
      // ~8000 K overcast daylight / cool LED: blackbody sRGB ≈ (227, 233, 255).
      const Eigen::Vector3f tint{0.89f, 0.91f, 1.0f};
      light.ambient_rgb = 0.46f * tint;
      light.key_rgb = 0.66f * tint;
      light.background_rgb = 0.26f * tint;
      break;
    }
  }
  return light;
}

Lighting scaled(Lighting light, float level) {
  light.ambient_rgb *= level;
  light.key_rgb *= level;
  light.background_rgb *= level;
  return light;
}

}  // namespace handover::sim
