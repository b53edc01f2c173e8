#pragma once
// Where shipped data is found: scenarios, object catalogue and textures (sim), the object
// database and the held-object SVM (vision). One rule for engine, simulator and tools.

#include <filesystem>

namespace handover {

/// $HANDOVER_RESOURCES if set, else the source tree's resources/ this build was configured from.
std::filesystem::path resourceDir();

}  // namespace handover
