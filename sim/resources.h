#pragma once
// Where shipped data (scenarios, object catalogue, textures) is found.

#include <filesystem>

namespace handover::sim {

/// $HANDOVER_RESOURCES if set, else the source tree's resources/ this build was configured from.
std::filesystem::path resourceDir();

}  // namespace handover::sim
