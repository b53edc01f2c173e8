#pragma once
// Perception for tests that drive the engine without a simulator or camera images.

#include "engine/perception/perception.h"

namespace handover::test {

/// Perception that never finds anything (the frames' content is never looked at).
class SeesNothing final : public perception::Perception {
 public:
  const perception::Percept& perceive(const perception::Request&,
                                      const CameraFrame& frame) override {
    out_ = {};
    out_.stamp_s = frame.stamp_s;
    out_.T_world_camera = frame.T_world_camera;
    return out_;
  }
  void reset() override {}

 private:
  perception::Percept out_;
};

}  // namespace handover::test
