#pragma once
// Synthesised speech: mono 16-bit PCM at the synthesiser's sample rate.

#include <QtGlobal>
#include <vector>

namespace handover::voice {

struct Pcm {
  int sample_rate = 22050;
  std::vector<qint16> samples;  ///< Mono.
  double durationS() const { return sample_rate > 0 ? double(samples.size()) / sample_rate : 0.0; }
};

}  // namespace handover::voice
