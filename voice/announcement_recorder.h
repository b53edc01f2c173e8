#pragma once
// An episode's announcements as sound, next to its record (handover-run --record DIR): each as
// DIR/announce_NN_<t>s.wav, and DIR/announcements.csv (t_s, text, file), so a person can
// listen to what the robot said and when. Synthesised after the episode, not during it.

#include <filesystem>
#include <string>
#include <vector>

#include "voice/voice_settings.h"

namespace handover::voice {

class AnnouncementRecorder {
 public:
  struct Entry {
    double t_s = 0.0;
    std::string source_text;  ///< The engine's English source string.
  };

  void add(double t_s, std::string source_text);
  const std::vector<Entry>& entries() const { return entries_; }

  /// Writes the WAV files and the index, each atomically, translated with
  /// QCoreApplication::translate("Announcement", …) and spoken in settings.language; throws
  /// std::runtime_error naming the file that could not be written (or the synthesis error).
  void save(const std::filesystem::path& dir, const VoiceSettings& settings) const;

  /// "announce_03_12.40s.wav" for the third announcement, at 12.4 s.
  static std::string fileName(int number, double t_s);

 private:
  std::vector<Entry> entries_;
};

}  // namespace handover::voice
