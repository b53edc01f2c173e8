#pragma once
// Every name Phase::name() and Engine::phaseName() can return, marked for Qt Linguist in
// context "Phase". The engine's names are identifiers ("find-hand"); the console shows them
// through QCoreApplication::translate("Phase", name), so a translation may give each a word
// for the operator while the logs and records keep the identifier.

#include <vector>

namespace handover::task {

/// The phase names of the three flows (toHumanPhases, fromHumanPhases, safeEndPhases) and the
/// engine's states outside a phase ("idle", "done", "failed"), each once.
const std::vector<const char*>& allPhaseNames();

}  // namespace handover::task
