#include "runner/bench/bench_options.h"

#include <QFileInfo>
#include <stdexcept>

namespace handover::bench {

namespace {

[[noreturn]] void bad(const QString& message) {
  throw std::invalid_argument(message.toStdString());
}

qulonglong positive(const QString& option, const QString& text) {
  bool ok = false;
  const qulonglong v = text.toULongLong(&ok);
  if (!ok || v == 0)
    bad(QString("%1: '%2' is not a positive integer").arg(option, text));
  return v;
}

/// Walks the arguments; `--name=value` and `--name value` are the same.
class Args {
 public:
  explicit Args(const QStringList& args) {
    for (const QString& a : args) {
      const qsizetype eq = a.indexOf('=');
      if (a.startsWith("--") && eq > 2) {
        list_ << a.left(eq) << a.mid(eq + 1);
      } else {
        list_ << a;
      }
    }
  }
  bool done() const { return at_ >= list_.size(); }
  QString next() { return list_[at_++]; }
  /// The value after `option`; a missing one (or another option) is an error naming it.
  QString value(const QString& option) {
    if (done() || isOption(list_[at_]))
      bad(QString("%1: needs a value").arg(option));
    return next();
  }
  /// Every value up to the next option.
  QStringList values(const QString& option) {
    QStringList out;
    while (!done() && !isOption(list_[at_]))
      out << next();
    if (out.isEmpty())
      bad(QString("%1: needs at least one value").arg(option));
    return out;
  }
  static bool isOption(const QString& a) { return a.startsWith("--"); }

 private:
  QStringList list_;
  qsizetype at_ = 0;
};

MergeOptions parseMerge(Args& args) {
  MergeOptions m;
  while (!args.done()) {
    const QString a = args.next();
    if (a == "--out")
      m.out = args.value(a);
    else if (Args::isOption(a))
      bad(QString("merge: unknown option '%1'").arg(a));
    else
      m.dirs << a;
  }
  if (m.dirs.isEmpty())
    bad("merge: no shard directories (merge DIR... --out DIR)");
  if (m.out.isEmpty())
    bad("merge: --out: missing (where to write the merged episodes.jsonl, summary.json, "
        "report.md)");
  for (const QString& dir : m.dirs)
    if (!QFileInfo(dir).isDir())
      bad(QString("merge: '%1': no such directory").arg(dir));
  return m;
}

RunOptions parseRun(Args& args, int default_jobs) {
  RunOptions r;
  r.jobs = default_jobs;
  bool seed_given = false;
  while (!args.done()) {
    const QString a = args.next();
    if (a == "--population") {
      r.population = positive(a, args.value(a));
    } else if (a == "--scenarios") {
      r.scenarios << args.values(a);
    } else if (a == "--seed") {
      const QString v = args.value(a);
      bool ok = false;
      r.seed = v.toULongLong(&ok);
      if (!ok)
        bad(QString("--seed: '%1' is not a non-negative integer").arg(v));
      seed_given = true;
    } else if (a == "--perception") {
      r.perception = args.value(a);
      if (r.perception != "vision" && r.perception != "truth")
        bad(QString("--perception: '%1' is neither vision nor truth").arg(r.perception));
    } else if (a == "--jobs") {
      const QString v = args.value(a);
      const qulonglong jobs = positive(a, v);
      if (jobs > 1024)
        bad(QString("--jobs: '%1' is more than 1024 processes").arg(v));
      r.jobs = static_cast<int>(jobs);
    } else if (a == "--out") {
      r.out = args.value(a);
    } else if (a == "--shard") {
      r.shard = parseShard(args.value(a));
    } else if (a == "--timeout") {
      const QString v = args.value(a);
      bool ok = false;
      r.timeout_s = v.toDouble(&ok);
      if (!ok || !(r.timeout_s > 0.0))
        bad(QString("--timeout: '%1' is not a positive number of seconds").arg(v));
    } else if (Args::isOption(a)) {
      bad(QString("unknown option '%1' (see --help)").arg(a));
    } else {
      bad(QString("unexpected argument '%1' (scenario files follow --scenarios)").arg(a));
    }
  }
  if (r.population && !r.scenarios.isEmpty())
    bad("--population and --scenarios: give one of them");
  if (!r.population && r.scenarios.isEmpty())
    bad("give --population N or --scenarios FILE... (see --help)");
  if (seed_given && !r.population)
    bad("--seed: only with --population (a scenario file carries its own seed)");
  if (r.out.isEmpty())
    bad("--out: missing (where to write episodes.jsonl, summary.json and report.md)");
  for (const QString& file : r.scenarios)
    if (!QFileInfo(file).isFile())
      bad(QString("--scenarios: '%1': no such file").arg(file));
  return r;
}

}  // namespace

Command parseCommand(const QStringList& list, int default_jobs) {
  Command c;
  if (list.contains("--help") || list.contains("-h")) {
    c.kind = Command::Kind::Help;
    return c;
  }
  Args args(list);
  if (!list.isEmpty() && list.first() == "merge") {
    args.next();
    c.kind = Command::Kind::Merge;
    c.merge = parseMerge(args);
    return c;
  }
  c.run = parseRun(args, default_jobs);
  return c;
}

QString usage() {
  return QStringLiteral(
      "Usage:\n"
      "  handover-bench --population N [--seed S] --perception vision|truth [--jobs J]\n"
      "                 --out DIR [--shard K/M] [--timeout SECONDS]\n"
      "  handover-bench --scenarios FILE... --perception vision|truth [--jobs J]\n"
      "                 --out DIR [--shard K/M] [--timeout SECONDS]\n"
      "  handover-bench merge DIR... --out DIR\n"
      "\n"
      "Runs handover episodes as handover-run processes, J at a time (default: the cores), and\n"
      "writes DIR/episodes.jsonl (one outcome per episode, in episode order), DIR/summary.json\n"
      "and DIR/report.md with DIR/plots/*.png. --population draws N scenarios of population\n"
      "seed S (default 1) into DIR/scenarios/. --shard K/M runs the episodes whose index % M is\n"
      "K-1; `merge` puts shards back together. --timeout (default 900 s) kills an episode that\n"
      "takes longer; it is recorded as crashed. --perception defaults to vision.\n"
      "Exit 0 when the results are written, 1 when the run could not be done, 2 on bad input,\n"
      "128 + the signal after SIGINT/SIGTERM (finished episodes: DIR/episodes.partial.jsonl).\n"
      "See docs/bench.md.\n");
}

}  // namespace handover::bench
