#pragma once
// Strict reading of the engine's JSON model files (arm model, gripper, workcell): every key must
// be read or it is "unknown" (a typo, or a field this version does not know), and every error
// names the file and the field. Files are read whole, then parsed; nothing is half-applied.

#include <Eigen/Core>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QSet>
#include <QString>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace handover::control {

/// The file's top-level JSON object; throws std::runtime_error naming the file and `what` it
/// should hold (e.g. "arm model") when it cannot be read or is not a JSON object.
QJsonObject readJsonObject(const std::filesystem::path& path, const char* what);

/// Reads one JSON object strictly: every key must be consumed by a getter or it is "unknown".
class StrictObject {
 public:
  StrictObject(QJsonObject object, std::string file, std::string where)
      : object_(std::move(object)), file_(std::move(file)), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(file_ + ": field '" + path(field) + "' " + what);
  }

  bool has(const char* key) const { return object_.contains(QLatin1String(key)); }

  double number(const char* key) {
    const QJsonValue v = take(key);
    if (!v.isDouble()) {
      fail(key, "must be a number");
    }
    const double d = v.toDouble();
    if (!std::isfinite(d)) {
      fail(key, "must be finite");
    }
    return d;
  }

  std::string string(const char* key) {
    const QJsonValue v = take(key);
    if (!v.isString()) {
      fail(key, "must be a string");
    }
    return v.toString().toStdString();
  }

  template <int N>
  Eigen::Matrix<double, N, 1> vector(const char* key) {
    const QJsonValue v = take(key);
    if (!v.isArray() || v.toArray().size() != N) {
      fail(key, "must be an array of " + std::to_string(N) + " numbers");
    }
    const QJsonArray a = v.toArray();
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) {
      if (!a.at(i).isDouble() || !std::isfinite(a.at(i).toDouble())) {
        fail(std::string(key) + "[" + std::to_string(i) + "]", "must be a finite number");
      }
      out(i) = a.at(i).toDouble();
    }
    return out;
  }

  StrictObject object(const char* key) {
    const QJsonValue v = take(key);
    if (!v.isObject()) {
      fail(key, "must be an object");
    }
    return StrictObject(v.toObject(), file_, path(key));
  }

  QJsonArray array(const char* key) {
    const QJsonValue v = take(key);
    if (!v.isArray()) {
      fail(key, "must be an array");
    }
    return v.toArray();
  }

  StrictObject element(const QJsonArray& a, const char* key, int i) const {
    const std::string name = std::string(key) + "[" + std::to_string(i) + "]";
    if (!a.at(i).isObject()) {
      fail(name, "must be an object");
    }
    return StrictObject(a.at(i).toObject(), file_, path(name));
  }

  /// The value as it is, for shapes the getters do not cover (marked as read).
  QJsonValue value(const char* key) { return take(key); }

  /// Call when done: any key not read is a typo or a field this version does not know.
  void rejectUnknown() const {
    for (const QString& key : object_.keys()) {
      if (!used_.contains(key)) {
        fail(key.toStdString(), "is unknown");
      }
    }
  }

 private:
  QJsonValue take(const char* key) {
    const QString k = QString::fromLatin1(key);
    if (!object_.contains(k)) {
      fail(key, "is missing");
    }
    used_.insert(k);
    return object_.value(k);
  }

  std::string path(const std::string& field) const {
    return where_.empty() ? field : where_ + "." + field;
  }

  QJsonObject object_;
  std::string file_;
  std::string where_;
  QSet<QString> used_;
};

}  // namespace handover::control
