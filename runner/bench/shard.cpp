#include "runner/bench/shard.h"

#include <QStringList>
#include <stdexcept>

namespace handover::bench {

Shard parseShard(const QString& text) {
  const auto fail = [&](const QString& why) {
    throw std::invalid_argument(QString("--shard: '%1' %2").arg(text, why).toStdString());
  };
  const QStringList parts = text.split('/');
  if (parts.size() != 2)
    fail("is not K/M (e.g. 3/16)");
  bool ok_k = false;
  bool ok_m = false;
  const int k = parts[0].toInt(&ok_k);
  const int m = parts[1].toInt(&ok_m);
  if (!ok_k || !ok_m)
    fail("is not K/M with whole numbers K and M");
  if (m < 1)
    fail("has M < 1 (there is no zero shards' run)");
  if (k < 1 || k > m)
    fail(QString("has K outside 1 … %1 (K is 1-based)").arg(m));
  return Shard{k, m};
}

}  // namespace handover::bench
