# The voice: the announcer's logic on a handed clock, espeak-ng synthesis and WAV files, the
# Voice pipeline offscreen (no sound card), and the announcement registry against episodes.
foreach(suite announcer synth voice)
  handover_add_test(test_voice_${suite} SOURCES test_voice_${suite}.cpp LIBS handover_voice)
endforeach()
handover_add_test(test_voice_registry SOURCES test_voice_registry.cpp
  LIBS handover_voice handover_episode)
