#include "voice/voice_log.h"

namespace handover::voice {
Q_LOGGING_CATEGORY(lcVoice, "handover.voice")
}
