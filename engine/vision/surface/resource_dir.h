#pragma once
// Where the engine finds shipped data: the same rule as the simulator's (sim/resources.h),
// restated here because the engine must not depend on sim/.

#include <filesystem>

namespace handover::vision {

/// $HANDOVER_RESOURCES if set, else the compiled-in source tree's resources/.
std::filesystem::path resourceDir();

/// The surface detector's object database: resourceDir()/object_db.
std::filesystem::path defaultObjectDbDir();

}  // namespace handover::vision
