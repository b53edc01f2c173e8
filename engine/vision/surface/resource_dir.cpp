#include "engine/vision/surface/resource_dir.h"

#include <cstdlib>

namespace handover::vision {

std::filesystem::path resourceDir() {
  if (const char* env = std::getenv("HANDOVER_RESOURCES"); env != nullptr && *env != '\0')
    return env;
  return HANDOVER_RESOURCE_DIR;
}

std::filesystem::path defaultObjectDbDir() {
  return resourceDir() / "object_db";
}

}  // namespace handover::vision
