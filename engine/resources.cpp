#include "engine/resources.h"

#include <cstdlib>

namespace handover {

std::filesystem::path resourceDir() {
  if (const char* env = std::getenv("HANDOVER_RESOURCES"); env != nullptr && *env != '\0') {
    return env;
  }
  return HANDOVER_RESOURCE_DIR;
}

}  // namespace handover
