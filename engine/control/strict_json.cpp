#include "engine/control/strict_json.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonParseError>

namespace handover::control {

QJsonObject readJsonObject(const std::filesystem::path& path, const char* what) {
  const std::string file = path.string();
  QFile f(QString::fromStdString(file));
  if (!f.open(QIODevice::ReadOnly)) {
    throw std::runtime_error(file + ": cannot open " + what + " (" + f.errorString().toStdString() +
                             ")");
  }
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
  if (error.error != QJsonParseError::NoError) {
    throw std::runtime_error(file + ": not valid JSON at offset " + std::to_string(error.offset) +
                             " (" + error.errorString().toStdString() + ")");
  }
  if (!doc.isObject()) {
    throw std::runtime_error(file + ": the " + what + " must be a JSON object");
  }
  return doc.object();
}

}  // namespace handover::control
