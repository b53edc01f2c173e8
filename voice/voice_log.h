#pragma once
// The voice's log category: QT_LOGGING_RULES="handover.voice.debug=true" shows what it says.

#include <QLoggingCategory>

namespace handover::voice {
Q_DECLARE_LOGGING_CATEGORY(lcVoice)
}
