#pragma once
// Where the surface detector's shipped object database lives.

#include <filesystem>

#include "engine/resources.h"

namespace handover::vision {

/// resourceDir()/object_db.
inline std::filesystem::path defaultObjectDbDir() {
  return resourceDir() / "object_db";
}

}  // namespace handover::vision
