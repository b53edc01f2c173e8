#pragma once
// The one exception type of sim/render: its message names what failed and, where known, the fix.

#include <stdexcept>

namespace handover::sim {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace handover::sim
