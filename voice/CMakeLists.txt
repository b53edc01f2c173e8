# The robot's voice (000 §3 announcements): the announcer's queue, espeak-ng synthesis,
# playback through Qt Multimedia, WAV files. The console and the headless runner link it.
add_library(handover_voice STATIC
  announcement_recorder.cpp announcement_recorder.h
  announcer.cpp announcer.h
  audio_output.cpp audio_output.h
  pcm.h
  synthesizer.cpp synthesizer.h
  voice.cpp voice.h
  voice_log.cpp voice_log.h
  voice_settings.cpp voice_settings.h
  wav.cpp wav.h
)
target_include_directories(handover_voice PUBLIC ${CMAKE_SOURCE_DIR})
# The engine's events and announcement registry; espeak-ng stays private (one owner).
target_link_libraries(handover_voice PUBLIC handover_task Qt6::Core Qt6::Multimedia
  PRIVATE PkgConfig::ESPEAK)
