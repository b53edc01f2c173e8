#include "voice/announcement_recorder.h"

#include <QCoreApplication>
#include <QDir>
#include <QSaveFile>
#include <cstdio>
#include <stdexcept>

#include "voice/synthesizer.h"
#include "voice/wav.h"

namespace handover::voice {
namespace {

QByteArray csvField(const QString& text) {
  QByteArray f = text.toUtf8();
  f.replace('"', "\"\"");
  return '"' + f + '"';
}

}  // namespace

void AnnouncementRecorder::add(double t_s, std::string source_text) {
  entries_.push_back({t_s, std::move(source_text)});
}

std::string AnnouncementRecorder::fileName(int number, double t_s) {
  char name[64];
  std::snprintf(name, sizeof name, "announce_%02d_%.2fs.wav", number, t_s);
  return name;
}

void AnnouncementRecorder::save(const std::filesystem::path& dir,
                                const VoiceSettings& settings) const {
  const QString qdir = QString::fromStdString(dir.string());
  if (!QDir().mkpath(qdir))
    throw std::runtime_error("cannot create " + dir.string());
  SynthesisParams params;
  params.voice = espeakVoiceName(settings);
  params.rate_wpm = settings.rate_wpm;
  params.volume = settings.volume;
  params.pitch = settings.pitch;
  Synthesizer& synth = Synthesizer::instance();
  QByteArray index = "t_s,text,file\n";
  int number = 0;
  for (const Entry& e : entries_) {
    ++number;
    const QString text = QCoreApplication::translate("Announcement", e.source_text.c_str());
    const Pcm pcm = synth.synthesize(text, params);
    if (pcm.samples.empty())
      throw std::runtime_error("cannot synthesise \"" + text.toStdString() +
                               "\": " + synth.error().toStdString());
    const std::string name = fileName(number, e.t_s);
    QString error;
    if (!writeWav(QDir(qdir).filePath(QString::fromStdString(name)), pcm, &error))
      throw std::runtime_error(error.toStdString());
    index += QByteArray::number(e.t_s, 'f', 3) + ',' + csvField(text) + ',' +
             QByteArray::fromStdString(name) + '\n';
  }
  QSaveFile file(QDir(qdir).filePath(QStringLiteral("announcements.csv")));
  if (!file.open(QIODevice::WriteOnly) || file.write(index) != index.size() || !file.commit())
    throw std::runtime_error((dir / "announcements.csv").string() + ": " +
                             file.errorString().toStdString());
}

}  // namespace handover::voice
