#pragma once
// The embedded simulation as an episode source: runner::EpisodeRun (the composition root
// handover-run and the tests use) behind the console's EpisodeSource. The simulator's own
// types stay in the .cpp; what the console gets from it is the overview camera and the truth
// measures of EpisodeEnd.

#include <memory>

#include "runner/episode.h"
#include "runner/episode_source.h"

namespace handover::runner {

class SimEpisodeSource : public EpisodeSource {
 public:
  /// Resolves and checks everything (throws like EpisodeRun).
  explicit SimEpisodeSource(const EpisodeOptions& options);
  ~SimEpisodeSource() override;

  void start() override;
  bool step() override;
  EpisodeEnd finish() override;
  void cancel() override;
  void emergencyStop() override;
  double now_s() const override;
  const task::TaskSpec& task() const override;
  const task::Engine& engine() const override;
  task::EventQueue drainEvents() override;
  bool renderOverview(RgbdFrame& frame) override;
  VisionDetections visionDetections() const override;

 private:
  EpisodeRun run_;
};

}  // namespace handover::runner
