// The shipped translations (translations/handover_<lang>.ts): every message translated and
// consistent, every spoken text and phase name present in each language, the compiled .qm
// files embedded in the binary and actually translating. translations_current (CTest) runs
// shippedFilesAreComplete on an lupdate-refreshed copy to catch texts added to the sources.
#include <QFile>
#include <QRegularExpression>
#include <QSet>
#include <QTranslator>
#include <QXmlStreamReader>
#include <QtTest>
#include <set>
#include <string>

#include "engine/task/announcements.h"
#include "engine/task/phase_names.h"
#include "engine/task/phases.h"
#include "translations/translations.h"

namespace handover {
namespace {

struct Message {
  QString context;
  QString source;
  QStringList translations;  // one, or one per numerus form
  QString type;              // "", "unfinished", "vanished", "obsolete"
};

struct TsFile {
  QString language;
  QList<Message> messages;
  QString error;
};

/// Where the .ts files are read: the source tree, or HANDOVER_TS_DIR (translations_current
/// points it at a copy lupdate has just refreshed).
QString tsDir() {
  const QByteArray dir = qgetenv("HANDOVER_TS_DIR");
  return dir.isEmpty() ? QStringLiteral(HANDOVER_TRANSLATIONS_DIR) : QString::fromLocal8Bit(dir);
}

QString tsPath(const QString& language) {
  return tsDir() + QStringLiteral("/handover_%1.ts").arg(language);
}

TsFile readTs(const QString& path) {
  TsFile ts;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    ts.error = QStringLiteral("cannot open %1").arg(path);
    return ts;
  }
  QXmlStreamReader xml(&file);
  QString context;
  Message message;
  bool in_message = false;
  bool in_translation = false;
  bool numerus = false;
  QString text;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement()) {
      const auto name = xml.name();
      if (name == QLatin1String("TS")) {
        ts.language = xml.attributes().value(QLatin1String("language")).toString();
      } else if (name == QLatin1String("context")) {
        context.clear();
      } else if (name == QLatin1String("name") && !in_message) {
        context = xml.readElementText();
      } else if (name == QLatin1String("message")) {
        message = Message{context, {}, {}, {}};
        in_message = true;
      } else if (name == QLatin1String("source") && in_message) {
        message.source = xml.readElementText();
      } else if (name == QLatin1String("translation") && in_message) {
        message.type = xml.attributes().value(QLatin1String("type")).toString();
        in_translation = true;
        numerus = false;
        text.clear();
      } else if (name == QLatin1String("numerusform") && in_translation) {
        message.translations << xml.readElementText();
        numerus = true;
      }
    } else if (xml.isCharacters() && in_translation) {
      // Text directly inside <translation> (no numerus forms), possibly in several pieces.
      text += xml.text();
    } else if (xml.isEndElement() && xml.name() == QLatin1String("translation")) {
      if (!numerus)
        message.translations << text;
      in_translation = false;
    } else if (xml.isEndElement() && xml.name() == QLatin1String("message")) {
      if (message.translations.isEmpty())
        message.translations << QString();
      ts.messages << message;
      in_message = false;
    }
  }
  if (xml.hasError())
    ts.error =
        QStringLiteral("%1: %2 (line %3)").arg(path, xml.errorString()).arg(xml.lineNumber());
  return ts;
}

/// The placeholders of a text, each once, sorted: "%1 of %2" → {"%1", "%2"}.
QStringList placeholders(const QString& text) {
  static const QRegularExpression re(QStringLiteral("%(\\d+|n)"));
  QSet<QString> found;
  for (auto it = re.globalMatch(text); it.hasNext();)
    found.insert(it.next().captured(0));
  QStringList sorted(found.begin(), found.end());
  sorted.sort();
  return sorted;
}

bool hasCyrillic(const QString& text) {
  for (const QChar c : text)
    if (c.unicode() >= 0x0400 && c.unicode() <= 0x04FF)
      return true;
  return false;
}

std::set<std::string> phaseNamesOf(const task::PhaseList& phases) {
  std::set<std::string> names;
  for (const auto& phase : phases)
    names.insert(phase->name());
  return names;
}

}  // namespace

class TestI18n : public QObject {
  Q_OBJECT

 private slots:
  void shippedFilesAreComplete_data() {
    QTest::addColumn<QString>("language");
    for (const QString& language : i18n::shippedLanguages())
      QTest::newRow(qPrintable(language)) << language;
  }
  /// Every message has a finished, non-empty translation with the source's placeholders.
  void shippedFilesAreComplete() {
    QFETCH(QString, language);
    const TsFile ts = readTs(tsPath(language));
    QVERIFY2(ts.error.isEmpty(), qPrintable(ts.error));
    QVERIFY2(ts.language.startsWith(language), qPrintable(ts.language));
    QVERIFY(!ts.messages.isEmpty());
    QStringList problems;
    for (const Message& m : ts.messages) {
      const QString where = QStringLiteral("[%1] \"%2\"").arg(m.context, m.source);
      if (!m.type.isEmpty()) {
        problems << QStringLiteral("%1 is %2").arg(where, m.type);
        continue;
      }
      for (const QString& t : m.translations) {
        if (t.trimmed().isEmpty())
          problems << QStringLiteral("%1 has an empty translation").arg(where);
        else if (placeholders(t) != placeholders(m.source))
          problems << QStringLiteral("%1: placeholders of \"%2\" differ").arg(where, t);
      }
    }
    for (const QString& p : problems)
      qWarning().noquote() << language << p;
    QVERIFY2(problems.isEmpty(),
             qPrintable(QStringLiteral("%1 problem(s) in handover_%2.ts, listed above")
                            .arg(problems.size())
                            .arg(language)));
  }

  void everySpokenTextAndPhaseIsInEachFile_data() { shippedFilesAreComplete_data(); }
  /// The announcements and phase names are not tr() calls in the window: a missing one would
  /// not show as unfinished, so each is looked up by its text.
  void everySpokenTextAndPhaseIsInEachFile() {
    QFETCH(QString, language);
    const TsFile ts = readTs(tsPath(language));
    QVERIFY2(ts.error.isEmpty(), qPrintable(ts.error));
    QSet<QString> present;
    for (const Message& m : ts.messages)
      present.insert(m.context + QLatin1Char('\x1f') + m.source);
    QStringList missing;
    const auto check = [&](const char* context, const std::vector<const char*>& texts) {
      for (const char* text : texts) {
        const QString source = QString::fromUtf8(text);
        if (!present.contains(QLatin1String(context) + QLatin1Char('\x1f') + source))
          missing << QStringLiteral("[%1] \"%2\"").arg(QLatin1String(context), source);
      }
    };
    check("Announcement", task::allAnnouncements());
    check("Phase", task::allPhaseNames());
    QVERIFY2(missing.isEmpty(), qPrintable(missing.join(QStringLiteral(", "))));
  }

  void compiledTranslationsAreEmbedded_data() { shippedFilesAreComplete_data(); }
  /// The .qm is a resource of this binary (through handover_translations) and translates each
  /// announcement and phase name to a text of its own.
  void compiledTranslationsAreEmbedded() {
    QFETCH(QString, language);
    const QString resource = i18n::translationResource(language);
    QCOMPARE(resource, QStringLiteral(":/i18n/handover_%1.qm").arg(language));
    QVERIFY2(QFile::exists(resource), qPrintable(resource));
    QTranslator translator;
    QVERIFY(translator.load(resource));
    QVERIFY(!translator.isEmpty());
    for (const char* text : task::allAnnouncements()) {
      const QString translated = translator.translate("Announcement", text);
      QVERIFY2(!translated.isEmpty() && translated != QString::fromUtf8(text), text);
      if (language == QLatin1String("ru"))
        QVERIFY2(hasCyrillic(translated), qPrintable(translated));
    }
    for (const char* name : task::allPhaseNames()) {
      const QString translated = translator.translate("Phase", name);
      QVERIFY2(!translated.isEmpty(), name);
      if (language == QLatin1String("ru"))
        QVERIFY2(hasCyrillic(translated), qPrintable(translated));
    }
  }

  /// Installed, the translation reaches QCoreApplication::translate (what the voice and the
  /// panes call), and removing it brings the English back.
  void installedTranslatorTranslatesThroughTheApplication() {
    QTranslator translator;
    QVERIFY(translator.load(i18n::translationResource(QStringLiteral("de"))));
    const char* done = task::announce::kDone;
    QVERIFY(QCoreApplication::installTranslator(&translator));
    const QString german = QCoreApplication::translate("Announcement", done);
    QVERIFY(QCoreApplication::removeTranslator(&translator));
    QVERIFY2(german != QLatin1String(done), qPrintable(german));
    QCOMPARE(QCoreApplication::translate("Announcement", done), QString::fromUtf8(done));
  }

  /// The registry lupdate reads is the engine's flows: every phase of each is in it, and
  /// nothing is in it twice.
  void phaseRegistryCoversEveryFlow() {
    std::set<std::string> registry;
    for (const char* name : task::allPhaseNames())
      QVERIFY2(registry.insert(name).second, name);
    std::set<std::string> flows;
    for (const auto& names :
         {phaseNamesOf(task::toHumanPhases()), phaseNamesOf(task::fromHumanPhases()),
          phaseNamesOf(task::safeEndPhases())}) {
      QVERIFY(!names.empty());
      flows.insert(names.begin(), names.end());
    }
    for (const std::string& name : flows)
      QVERIFY2(registry.count(name) == 1, name.c_str());
    // Beyond the flows, only the engine's states outside a phase (Engine::phaseName).
    for (const std::string& name : registry)
      QVERIFY2(flows.count(name) == 1 || name == "idle" || name == "done" || name == "failed",
               name.c_str());
  }

  /// The parser itself: an unfinished, an empty and a mismatched message are all found.
  void parserFindsProblems() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QFile file(dir.filePath(QStringLiteral("x.ts")));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(R"(<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>Ctx</name>
    <message>
        <source>New %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Old</source>
        <translation>Alt</translation>
    </message>
    <message numerus="yes">
        <source>%n item(s)</source>
        <translation>
            <numerusform>%n Ding</numerusform>
            <numerusform>%n Dinge</numerusform>
        </translation>
    </message>
</context>
</TS>
)");
    file.close();
    const TsFile ts = readTs(file.fileName());
    QVERIFY2(ts.error.isEmpty(), qPrintable(ts.error));
    QCOMPARE(ts.language, QStringLiteral("de_DE"));
    QCOMPARE(ts.messages.size(), 3);
    QCOMPARE(ts.messages[0].context, QStringLiteral("Ctx"));
    QCOMPARE(ts.messages[0].type, QStringLiteral("unfinished"));
    QCOMPARE(ts.messages[0].translations, QStringList{QString()});
    QCOMPARE(ts.messages[1].translations, QStringList{QStringLiteral("Alt")});
    QCOMPARE(ts.messages[2].translations.size(), 2);
    QCOMPARE(placeholders(QStringLiteral("%2 of %1, %1")),
             (QStringList{QStringLiteral("%1"), QStringLiteral("%2")}));
    QVERIFY(placeholders(QStringLiteral("%1 mm")) != placeholders(QStringLiteral("mm")));
  }
};

}  // namespace handover

QTEST_GUILESS_MAIN(handover::TestI18n)
#include "test_i18n.moc"
