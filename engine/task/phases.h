#pragma once
// The two flows of 000 Fig. 3 as phase sequences, and the phases that end an episode safely.

#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "engine/task/phase.h"

namespace handover::task {

/// One flow's phases in order. A retry target is a PhaseRef that add() handed out, so it
/// always names an earlier phase of the same flow: a mistyped target cannot compile, and
/// check() proves the rest when the flow is built.
class PhaseList {
 public:
  template <class P, class... Args>
  PhaseRef add(Args&&... args) {
    phases_.push_back(std::make_unique<P>(std::forward<Args>(args)...));
    return PhaseRef{phases_.size() - 1};
  }
  std::size_t size() const { return phases_.size(); }
  bool empty() const { return phases_.empty(); }
  Phase& operator[](std::size_t i) const { return *phases_[i]; }
  auto begin() const { return phases_.begin(); }
  auto end() const { return phases_.end(); }
  /// Throws std::logic_error naming the phase whose retry target is not an earlier phase.
  const PhaseList& check() const;

 private:
  std::vector<std::unique_ptr<Phase>> phases_;
};

/// From the human (000 Fig. 3, right): find the carried object, track it at a safety distance
/// until the hand is stable, approach, close, interact until the human lets go, carry to the
/// place, put down, release, home.
PhaseList fromHumanPhases();
/// To the human (000 Fig. 3, left): find the object on the table, grasp it from the surface
/// (000 §3B), lift, find the load-free hand, track it, deliver onto the palm, interact until
/// the human takes it (pull or tap), release, home.
PhaseList toHumanPhases();
/// After a failure or a cancel: let go of what the human still holds, back away.
PhaseList safeEndPhases();

}  // namespace handover::task
