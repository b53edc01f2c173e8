#include "voice/wav.h"

#include <QFile>
#include <QSaveFile>
#include <QtEndian>
#include <cstring>

namespace handover::voice {
namespace {

void put32(QByteArray& b, quint32 v) {
  char c[4];
  qToLittleEndian(v, c);
  b.append(c, 4);
}
void put16(QByteArray& b, quint16 v) {
  char c[2];
  qToLittleEndian(v, c);
  b.append(c, 2);
}
quint32 get32(const char* p) {
  return qFromLittleEndian<quint32>(p);
}
quint16 get16(const char* p) {
  return qFromLittleEndian<quint16>(p);
}

}  // namespace

QByteArray wavBytes(const Pcm& pcm) {
  const quint32 data_bytes = quint32(pcm.samples.size() * sizeof(qint16));
  QByteArray b;
  b.reserve(int(44 + data_bytes));
  b.append("RIFF", 4);
  put32(b, 36 + data_bytes);
  b.append("WAVE", 4);
  b.append("fmt ", 4);
  put32(b, 16);
  put16(b, 1);  // PCM
  put16(b, 1);  // mono
  put32(b, quint32(pcm.sample_rate));
  put32(b, quint32(pcm.sample_rate) * 2);  // byte rate
  put16(b, 2);                             // block align
  put16(b, 16);                            // bits per sample
  b.append("data", 4);
  put32(b, data_bytes);
  for (qint16 s : pcm.samples)
    put16(b, quint16(s));
  return b;
}

bool writeWav(const QString& path, const Pcm& pcm, QString* error) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    if (error)
      *error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    return false;
  }
  const QByteArray bytes = wavBytes(pcm);
  if (file.write(bytes) != bytes.size() || !file.commit()) {
    if (error)
      *error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

std::optional<Pcm> parseWav(const QByteArray& bytes, WavInfo* info) {
  const char* p = bytes.constData();
  const qsizetype n = bytes.size();
  if (n < 12 || std::memcmp(p, "RIFF", 4) != 0 || std::memcmp(p + 8, "WAVE", 4) != 0)
    return std::nullopt;
  WavInfo w;
  bool have_fmt = false;
  const char* data = nullptr;
  qsizetype data_bytes = 0;
  for (qsizetype at = 12; at + 8 <= n;) {
    const qsizetype size = get32(p + at + 4);
    const char* body = p + at + 8;
    if (at + 8 + size > n)
      return std::nullopt;
    if (std::memcmp(p + at, "fmt ", 4) == 0 && size >= 16) {
      if (get16(body) != 1)
        return std::nullopt;  // not PCM
      w.channels = get16(body + 2);
      w.sample_rate = int(get32(body + 4));
      w.bits_per_sample = get16(body + 14);
      have_fmt = true;
    } else if (std::memcmp(p + at, "data", 4) == 0) {
      data = body;
      data_bytes = size;
    }
    at += 8 + size + (size & 1);  // chunks are padded to even sizes
  }
  if (!have_fmt || !data || w.bits_per_sample != 16 || w.channels < 1)
    return std::nullopt;
  w.frames = data_bytes / (2 * w.channels);
  Pcm pcm;
  pcm.sample_rate = w.sample_rate;
  pcm.samples.resize(std::size_t(w.frames));
  for (qint64 i = 0; i < w.frames; ++i)
    pcm.samples[std::size_t(i)] = qint16(get16(data + i * 2 * w.channels));
  if (info)
    *info = w;
  return pcm;
}

std::optional<Pcm> readWav(const QString& path, WavInfo* info) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return std::nullopt;
  return parseWav(file.readAll(), info);
}

}  // namespace handover::voice
