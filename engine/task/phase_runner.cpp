#include "engine/task/phase_runner.h"

#include "engine/task/announcements.h"

namespace handover::task {

void PhaseRunner::start(PhaseList flow, PhaseContext& ctx, const PhaseInputs& in,
                        EpisodeRecord& record) {
  phases_ = std::move(flow);
  in_safe_end_ = false;
  retries_ = 0;
  active_ = false;
  enter(0, ctx, in, record);
}

const char* PhaseRunner::phaseName() const {
  return index_ < phases_.size() ? phases_[index_].name() : "idle";
}

std::optional<std::pair<std::string, std::string>> PhaseRunner::pendingFailure() const {
  if (!in_safe_end_)
    return std::nullopt;
  return std::make_pair(pending_failure_, pending_detail_);
}

void PhaseRunner::enter(std::size_t index, PhaseContext& ctx, const PhaseInputs& in,
                        EpisodeRecord& record) {
  index_ = index;
  started_s_ = in.now_s;
  if (index >= phases_.size())
    return;
  active_ = true;
  Phase& phase = phases_[index];
  phase.onStart(ctx, in);
  record.post(EngineEvent::Kind::PhaseChanged, in.now_s, phase.name(), phase.name());
  record.announce(in.now_s, phase.name(), phase.announcement());
}

void PhaseRunner::leave(PhaseContext& ctx, double now_s, EpisodeRecord& record) {
  if (!active_ || index_ >= phases_.size())
    return;
  active_ = false;
  Phase& phase = phases_[index_];
  phase.onHalted(ctx);
  record.phaseRan(phase.name(), now_s - started_s_);
}

PhaseResult PhaseRunner::run(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) {
  Phase& phase = phases_[index_];
  PhaseResult result = phase.onRunning(ctx, in, out);
  if (result.status == PhaseResult::Status::Running &&
      in.in_phase_s > phase.timeout_s(ctx.settings.timeouts))
    result = PhaseResult::failed(phase.timeoutFailure(),
                                 std::string("phase ") + phase.name() + " timed out");
  return result;
}

void PhaseRunner::beginSafeEnd(std::string failure, std::string detail, PhaseContext& ctx,
                               const PhaseInputs& in, EpisodeRecord& record) {
  leave(ctx, in.now_s, record);
  record.post(EngineEvent::Kind::Error, in.now_s, phaseName(), failure + ": " + detail);
  pending_failure_ = std::move(failure);
  pending_detail_ = std::move(detail);
  in_safe_end_ = true;
  phases_ = safeEndPhases();
  enter(0, ctx, in, record);
}

std::optional<PhaseRunner::Ending> PhaseRunner::conclude(PhaseResult result, PhaseContext& ctx,
                                                         const PhaseInputs& in,
                                                         EpisodeRecord& record) {
  if (result.status == PhaseResult::Status::Running)
    return std::nullopt;
  const double now_s = in.now_s;
  if (result.status == PhaseResult::Status::Retry && !in_safe_end_) {
    // A retry goes back, never forward or nowhere: PhaseList::check proves the flows' own
    // targets, and this keeps a phase's mistake from leaving the flow.
    const bool back = result.retry_to && result.retry_to->index <= index_;
    if (back && retries_ < ctx.settings.max_retries) {
      ++retries_;
      const std::size_t to = result.retry_to->index;
      leave(ctx, now_s, record);
      record.post(EngineEvent::Kind::Status, now_s, phaseName(),
                  std::string("retry from ") + phases_[to].name() + ": " + result.detail);
      record.announce(now_s, phaseName(), announce::kTryAgain);
      enter(to, ctx, in, record);
      return std::nullopt;
    }
    result = PhaseResult::failed(
        phases_[index_].timeoutFailure(),
        result.detail + (back ? " (no retries left)" : " (retry to a phase that is not earlier)"));
  }
  if (result.status == PhaseResult::Status::Failure && !in_safe_end_) {
    // Trips and the operator's cancel said theirs already; a phase's failure says it here.
    record.announce(now_s, phaseName(), announce::forFailure(result.failure),
                    EngineEvent::Priority::Urgent);
    beginSafeEnd(result.failure, result.detail, ctx, in, record);
    return std::nullopt;
  }
  leave(ctx, now_s, record);
  if (index_ + 1 < phases_.size()) {
    enter(index_ + 1, ctx, in, record);
    return std::nullopt;
  }
  if (in_safe_end_)
    return Ending{pending_failure_, pending_detail_};
  return Ending{};
}

}  // namespace handover::task
