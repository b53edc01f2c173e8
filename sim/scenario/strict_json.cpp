#include "sim/scenario/strict_json.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace handover::sim {

namespace {
std::string compose(const std::string& file, const std::string& field, const std::string& detail) {
  if (field.empty())
    return file + ": " + detail;
  return file + ": field '" + field + "': " + detail;
}
}  // namespace

ScenarioError::ScenarioError(std::string file_path, std::string field_path,
                             const std::string& detail)
    : std::runtime_error(compose(file_path, field_path, detail)),
      file(std::move(file_path)),
      field(std::move(field_path)) {}

}  // namespace handover::sim

namespace handover::sim::json {

namespace {

QString qkey(std::string_view key) {
  return QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size()));
}

std::string formatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

/// The value as the author wrote it, shortened: what the error message shows after "got".
std::string render(const QJsonValue& v) {
  std::string text;
  switch (v.type()) {
    case QJsonValue::Null:
      return "null";
    case QJsonValue::Bool:
      return v.toBool() ? "true" : "false";
    case QJsonValue::Double:
      return formatNumber(v.toDouble());
    case QJsonValue::String:
      text = "\"" + v.toString().toStdString() + "\"";
      break;
    case QJsonValue::Array:
      text = QJsonDocument(v.toArray()).toJson(QJsonDocument::Compact).toStdString();
      break;
    case QJsonValue::Object:
      text = QJsonDocument(v.toObject()).toJson(QJsonDocument::Compact).toStdString();
      break;
    case QJsonValue::Undefined:
      return "nothing";
  }
  constexpr std::size_t kMax = 60;
  if (text.size() > kMax)
    text = text.substr(0, kMax) + "…";
  return text;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v))
    return false;
  if (min_open ? !(v > min) : !(v >= min))
    return false;
  return v <= max;
}

std::string Range::describe() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max) {
    return "a number in " + std::string(min_open ? "(" : "[") + formatNumber(min) + ", " +
           formatNumber(max) + "]";
  }
  if (has_min)
    return std::string("a number ") + (min_open ? "> " : "≥ ") + formatNumber(min);
  if (has_max)
    return "a number ≤ " + formatNumber(max);
  return "a number";
}

QJsonObject readDocument(const std::filesystem::path& file) {
  const std::string name = file.string();
  QFile f(QString::fromStdString(name));
  if (!f.open(QIODevice::ReadOnly)) {
    throw ScenarioError(name, "", "cannot open file: " + f.errorString().toStdString());
  }
  const QByteArray bytes = f.readAll();
  QJsonParseError error{};
  const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
  if (error.error != QJsonParseError::NoError) {
    // Line and column are what an editor shows; the offset is what Qt reports.
    const auto offset = std::clamp<qsizetype>(error.offset, 0, bytes.size());
    const qsizetype line = bytes.left(offset).count('\n') + 1;
    const qsizetype column = offset - (bytes.left(offset).lastIndexOf('\n') + 1) + 1;
    throw ScenarioError(name, "",
                        "invalid JSON at offset " + std::to_string(offset) + " (line " +
                            std::to_string(line) + ", column " + std::to_string(column) +
                            "): " + error.errorString().toStdString());
  }
  if (!doc.isObject())
    throw ScenarioError(name, "", "expected a JSON object at the top level");
  return doc.object();
}

Node::Node(QJsonObject object, std::string file, std::string path)
    : object_(std::move(object)), file_(std::move(file)), path_(std::move(path)) {}

std::string Node::fieldPath(std::string_view key) const {
  if (path_.empty())
    return std::string(key);
  if (!key.empty() && key.front() == '[')
    return path_ + std::string(key);
  return path_ + "." + std::string(key);
}

void Node::fail(std::string_view key, const std::string& detail) const {
  throw ScenarioError(file_, fieldPath(key), detail);
}

void Node::failExpected(std::string_view key, std::string_view what) const {
  fail(key, "expected " + std::string(what) + ", got " + render(object_.value(qkey(key))));
}

bool Node::has(std::string_view key) {
  known_.emplace(key);
  return object_.contains(qkey(key));
}

QJsonValue Node::require(std::string_view key, std::string_view what) {
  if (!has(key))
    fail(key, "missing (expected " + std::string(what) + ")");
  return object_.value(qkey(key));
}

double Node::number(std::string_view key, const Range& range) {
  const QJsonValue v = require(key, range.describe());
  if (!v.isDouble() || !range.contains(v.toDouble()))
    failExpected(key, range.describe());
  return v.toDouble();
}

double Node::number(std::string_view key, const Range& range, double fallback) {
  return has(key) ? number(key, range) : fallback;
}

std::uint64_t Node::unsignedInteger(std::string_view key, std::uint64_t max) {
  // JSON numbers are doubles: integers above 2^53 would silently change, so they are refused.
  const std::uint64_t limit = std::min<std::uint64_t>(max, std::uint64_t{1} << 53);
  const std::string what = "an integer in [0, " + std::to_string(limit) + "]";
  const QJsonValue v = require(key, what);
  const double d = v.toDouble(-1.0);
  if (!v.isDouble() || d < 0.0 || d > static_cast<double>(limit) || std::floor(d) != d) {
    failExpected(key, what);
  }
  return static_cast<std::uint64_t>(d);
}

int Node::integer(std::string_view key, int min, int max) {
  const std::string what =
      "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  const QJsonValue v = require(key, what);
  const double d = v.toDouble(std::nan(""));
  if (!v.isDouble() || !(d >= min && d <= max) || std::floor(d) != d)
    failExpected(key, what);
  return static_cast<int>(d);
}

bool Node::boolean(std::string_view key) {
  const QJsonValue v = require(key, "true or false");
  if (!v.isBool())
    failExpected(key, "true or false");
  return v.toBool();
}

bool Node::boolean(std::string_view key, bool fallback) {
  return has(key) ? boolean(key) : fallback;
}

std::string Node::string(std::string_view key) {
  const QJsonValue v = require(key, "a string");
  if (!v.isString())
    failExpected(key, "a string");
  return v.toString().toStdString();
}

std::string Node::string(std::string_view key, std::string_view fallback) {
  return has(key) ? string(key) : std::string(fallback);
}

std::string Node::chooseString(std::string_view key, const std::vector<std::string_view>& names) {
  std::string what = "one of";
  for (std::size_t i = 0; i < names.size(); ++i) {
    what += (i == 0 ? " \"" : ", \"") + std::string(names[i]) + "\"";
  }
  const QJsonValue v = require(key, what);
  const std::string value = v.toString().toStdString();
  if (!v.isString() || std::find(names.begin(), names.end(), value) == names.end()) {
    failExpected(key, what);
  }
  return value;
}

std::vector<double> Node::numbers(std::string_view key, std::size_t count, const Range& range) {
  const std::string what =
      "an array of " + std::to_string(count) + " numbers, each " + range.describe();
  const QJsonValue v = require(key, what);
  if (!v.isArray() || static_cast<std::size_t>(v.toArray().size()) != count) {
    failExpected(key, what);
  }
  std::vector<double> out;
  for (const QJsonValue& e : v.toArray()) {
    if (!e.isDouble() || !range.contains(e.toDouble()))
      failExpected(key, what);
    out.push_back(e.toDouble());
  }
  return out;
}

Eigen::Vector3d Node::vector3(std::string_view key, const Range& range) {
  const std::vector<double> v = numbers(key, 3, range);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d Node::vector3(std::string_view key, const Range& range,
                              const Eigen::Vector3d& fallback) {
  return has(key) ? vector3(key, range) : fallback;
}

Eigen::Vector3f Node::colour(std::string_view key) {
  return vector3(key, Range::between(0.0, 1.0)).cast<float>();
}

Eigen::Vector3f Node::colour(std::string_view key, const Eigen::Vector3f& fallback) {
  return has(key) ? colour(key) : fallback;
}

Node Node::object(std::string_view key) {
  const QJsonValue v = require(key, "an object");
  if (!v.isObject())
    failExpected(key, "an object");
  return Node(v.toObject(), file_, fieldPath(key));
}

std::optional<Node> Node::optionalObject(std::string_view key) {
  if (!has(key))
    return std::nullopt;
  return object(key);
}

std::map<std::string, std::string> Node::stringMap(std::string_view key) {
  const QJsonValue v = require(key, "an object of strings");
  if (!v.isObject())
    failExpected(key, "an object of strings");
  std::map<std::string, std::string> out;
  const QJsonObject o = v.toObject();
  for (auto it = o.begin(); it != o.end(); ++it) {
    if (!it.value().isString() || it.value().toString().isEmpty()) {
      throw ScenarioError(file_, fieldPath(key) + "." + it.key().toStdString(),
                          "expected a non-empty string");
    }
    out.emplace(it.key().toStdString(), it.value().toString().toStdString());
  }
  return out;
}

std::vector<Node> Node::objects(std::string_view key) {
  const QJsonValue v = require(key, "an array of objects");
  if (!v.isArray())
    failExpected(key, "an array of objects");
  std::vector<Node> out;
  const QJsonArray array = v.toArray();
  for (qsizetype i = 0; i < array.size(); ++i) {
    const std::string element_path = fieldPath(key) + "[" + std::to_string(i) + "]";
    if (!array[i].isObject()) {
      throw ScenarioError(file_, element_path, "expected an object, got " + render(array[i]));
    }
    out.emplace_back(array[i].toObject(), file_, element_path);
  }
  return out;
}

void Node::finish() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    const std::string key = it.key().toStdString();
    if (known_.count(key) != 0)
      continue;
    std::string detail = "unknown key";
    std::string nearest;
    std::size_t best = 3;  // suggest only near misses: a typo, not a different word
    for (const std::string& k : known_) {
      if (const std::size_t d = editDistance(key, k); d < best) {
        best = d;
        nearest = k;
      }
    }
    if (!nearest.empty())
      detail += " (did you mean '" + nearest + "'?)";
    if (!known_.empty()) {
      detail += "; known keys:";
      for (const std::string& k : known_)
        detail += " " + k;
    }
    fail(key, detail);
  }
}

}  // namespace handover::sim::json
