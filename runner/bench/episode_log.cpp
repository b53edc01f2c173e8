#include "runner/bench/episode_log.h"

#include <QDir>
#include <QJsonDocument>
#include <QSaveFile>
#include <algorithm>
#include <stdexcept>

namespace handover::bench {

PartialLog::PartialLog(const QString& dir) : file_(QDir(dir).filePath(kPartialFile)) {
  if (!file_.open(QIODevice::WriteOnly | QIODevice::Truncate))
    throw std::runtime_error(
        QString("%1: %2").arg(file_.fileName(), file_.errorString()).toStdString());
}

void PartialLog::append(const QJsonObject& line) {
  file_.write(QJsonDocument(line).toJson(QJsonDocument::Compact) + '\n');
  file_.flush();  // An interrupted run keeps every episode it finished.
}

void PartialLog::remove() {
  file_.close();
  file_.remove();
}

std::vector<QJsonObject> inEpisodeOrder(std::vector<QJsonObject> lines) {
  std::stable_sort(lines.begin(), lines.end(), [](const QJsonObject& a, const QJsonObject& b) {
    const qint64 ia = a.value("index").toInteger();
    const qint64 ib = b.value("index").toInteger();
    if (ia != ib)
      return ia < ib;
    return a.value("scenario").toString() < b.value("scenario").toString();
  });
  return lines;
}

void writeJsonLines(const QString& path, const std::vector<QJsonObject>& lines) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly))
    throw std::runtime_error(QString("%1: %2").arg(path, f.errorString()).toStdString());
  for (const QJsonObject& line : lines)
    f.write(QJsonDocument(line).toJson(QJsonDocument::Compact) + '\n');
  if (!f.commit())
    throw std::runtime_error(QString("%1: %2").arg(path, f.errorString()).toStdString());
}

std::vector<QJsonObject> readJsonLines(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    throw std::invalid_argument(QString("%1: %2").arg(path, f.errorString()).toStdString());
  std::vector<QJsonObject> lines;
  int number = 0;
  while (!f.atEnd()) {
    ++number;
    const QByteArray text = f.readLine().trimmed();
    if (text.isEmpty())
      continue;
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(text, &error);
    if (!doc.isObject())
      throw std::invalid_argument(
          QString("%1:%2: not a JSON object%3")
              .arg(path)
              .arg(number)
              .arg(doc.isNull() ? " (" + error.errorString() + ")" : QString())
              .toStdString());
    lines.push_back(doc.object());
  }
  return lines;
}

}  // namespace handover::bench
