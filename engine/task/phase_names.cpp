#include "engine/task/phase_names.h"

#include <QtGlobal>

namespace handover::task {

const std::vector<const char*>& allPhaseNames() {
  // The names are written out rather than collected from the flows: lupdate sees only literals.
  // A test (tests/i18n) checks that the list covers every phase of the three flows.
  static const std::vector<const char*> all{
      // Both flows (000 Fig. 3).
      QT_TRANSLATE_NOOP("Phase", "raise"),
      QT_TRANSLATE_NOOP("Phase", "find-object"),
      QT_TRANSLATE_NOOP("Phase", "close"),
      QT_TRANSLATE_NOOP("Phase", "lift"),
      QT_TRANSLATE_NOOP("Phase", "release"),
      QT_TRANSLATE_NOOP("Phase", "home"),
      // To the human.
      QT_TRANSLATE_NOOP("Phase", "over-object"),
      QT_TRANSLATE_NOOP("Phase", "touch-object"),
      QT_TRANSLATE_NOOP("Phase", "to-object"),
      QT_TRANSLATE_NOOP("Phase", "approach-object"),
      QT_TRANSLATE_NOOP("Phase", "to-human"),
      QT_TRANSLATE_NOOP("Phase", "find-hand"),
      QT_TRANSLATE_NOOP("Phase", "track-hand"),
      QT_TRANSLATE_NOOP("Phase", "over-palm"),
      QT_TRANSLATE_NOOP("Phase", "onto-palm"),
      QT_TRANSLATE_NOOP("Phase", "wait-take"),
      QT_TRANSLATE_NOOP("Phase", "back-off"),
      // From the human.
      QT_TRANSLATE_NOOP("Phase", "track-object"),
      QT_TRANSLATE_NOOP("Phase", "approach"),
      QT_TRANSLATE_NOOP("Phase", "wait-release"),
      QT_TRANSLATE_NOOP("Phase", "carry"),
      QT_TRANSLATE_NOOP("Phase", "put-down"),
      QT_TRANSLATE_NOOP("Phase", "clear"),
      // Safe end, after a failure or a cancel.
      QT_TRANSLATE_NOOP("Phase", "stop"),
      QT_TRANSLATE_NOOP("Phase", "let-go"),
      QT_TRANSLATE_NOOP("Phase", "back-away"),
      // The engine outside a phase (Engine::phaseName).
      QT_TRANSLATE_NOOP("Phase", "idle"),
      QT_TRANSLATE_NOOP("Phase", "done"),
      QT_TRANSLATE_NOOP("Phase", "failed"),
  };
  return all;
}

}  // namespace handover::task
