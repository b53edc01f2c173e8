#pragma once
// Utterances as PCM WAV files (RIFF, 16-bit, mono), so a person can listen to an episode.
// Written with QSaveFile: a crash never leaves half a file.

#include <QByteArray>
#include <QString>
#include <optional>

#include "voice/pcm.h"

namespace handover::voice {

/// The header fields of a PCM WAV file.
struct WavInfo {
  int channels = 0;
  int sample_rate = 0;
  int bits_per_sample = 0;
  qint64 frames = 0;  ///< Samples per channel.
};

QByteArray wavBytes(const Pcm& pcm);
/// Writes path atomically; false (and *error, if given) when it cannot.
bool writeWav(const QString& path, const Pcm& pcm, QString* error = nullptr);

/// Parses a 16-bit PCM WAV (any chunk order, unknown chunks skipped); nullopt when it is not
/// one. The samples are those of the first channel.
std::optional<Pcm> parseWav(const QByteArray& bytes, WavInfo* info = nullptr);
std::optional<Pcm> readWav(const QString& path, WavInfo* info = nullptr);

}  // namespace handover::voice
