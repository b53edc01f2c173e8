// The task panel (object database with thumbnails and graspability, places, Start / Pause /
// Abort with their shortcuts) and the connection pane (scenario, seed, perception, speed).

#include <QAction>
#include <QComboBox>
#include <QFile>
#include <QLineEdit>
#include <QRadioButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtTest>
#include <cmath>

#include "engine/resources.h"
#include "engine/task/engine_settings.h"
#include "engine/task/workcell.h"
#include "gui/widgets/connection_pane.h"
#include "gui/widgets/task_panel.h"
#include "sim/scenario/scenario.h"

using namespace handover;
using handover::console::ConnectionPane;
using handover::console::SessionConfig;
using handover::console::SessionState;
using handover::console::TaskChoice;
using handover::console::TaskPanel;

namespace {

/// Mean colour of the opaque pixels.
QColor meanColour(const QImage& image) {
  const QImage im = image.convertToFormat(QImage::Format_ARGB32);
  double r = 0, g = 0, b = 0;
  int n = 0;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < im.width(); ++x) {
      const QRgb p = im.pixel(x, y);
      if (qAlpha(p) < 250)
        continue;
      r += qRed(p);
      g += qGreen(p);
      b += qBlue(p);
      ++n;
    }
  if (n == 0)
    return {};
  return QColor(int(r / n), int(g / n), int(b / n));
}

bool near(const QColor& a, const QColor& b, int tolerance) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

int rowOf(const QTableWidget* table, int id) {
  for (int row = 0; row < table->rowCount(); ++row)
    if (table->item(row, 0)->data(TaskPanel::kObjectIdRole).toInt() == id)
      return row;
  return -1;
}

QToolButton* buttonOf(QWidget* panel, QAction* action) {
  for (QToolButton* b : panel->findChildren<QToolButton*>())
    if (b->defaultAction() == action)
      return b;
  return nullptr;
}

}  // namespace

class TestConsoleTaskPanel : public QObject {
  Q_OBJECT

  task::Workcell cell_;

 private slots:
  void initTestCase() { cell_ = task::loadWorkcell(); }

  void objectListHasEveryObjectWithAThumbnail() {
    TaskPanel panel(cell_);
    const QTableWidget* table = panel.objectTable();
    QCOMPARE(table->rowCount(), 20);
    int textured = 0;
    for (int row = 0; row < table->rowCount(); ++row) {
      const QTableWidgetItem* item = table->item(row, 0);
      const task::ObjectInfo* o =
          cell_.findObject(std::to_string(item->data(TaskPanel::kObjectIdRole).toInt()));
      QVERIFY(o);
      QVERIFY2(!item->icon().isNull(), o->name.c_str());
      const QImage icon = item->icon().pixmap(TaskPanel::kThumbnailPx).toImage();
      QCOMPARE(icon.width(), TaskPanel::kThumbnailPx);
      const QString file = item->data(TaskPanel::kThumbnailFileRole).toString();
      if (o->textured) {
        // From the object database's own image <id>-<name>-<face>.png.
        ++textured;
        QVERIFY2(QFileInfo(file).fileName().startsWith(
                     QStringLiteral("%1-%2-").arg(o->id).arg(QString::fromStdString(o->name))),
                 qPrintable(file));
        QVERIFY(QFileInfo::exists(file));
        const QImage source = QImage(file).scaled(TaskPanel::kThumbnailPx, TaskPanel::kThumbnailPx,
                                                  Qt::KeepAspectRatio, Qt::SmoothTransformation);
        QVERIFY2(near(meanColour(icon), meanColour(source), 6), o->name.c_str());
      } else {
        // A drawn swatch: its front face is the object's colour.
        QVERIFY(file.isEmpty());
        const QColor expected = QColor::fromRgbF(float(o->colour_rgb.x()), float(o->colour_rgb.y()),
                                                 float(o->colour_rgb.z()));
        const QColor centre = icon.pixelColor(icon.width() / 2, icon.height() / 2);
        QVERIFY2(near(centre, expected, 6), qPrintable(QStringLiteral("%1: %2 vs %3")
                                                           .arg(QString::fromStdString(o->name),
                                                                centre.name(), expected.name())));
      }
    }
    QCOMPARE(textured,
             7);  // juice-box, book, cereal-box, shoe-box, cracker-box, spice-jar, tea-tin
    // Different objects of the same shape look different (the colour reaches the swatch).
    const QImage red = table->item(rowOf(table, 2), 0)->icon().pixmap(48).toImage();
    const QImage purple = table->item(rowOf(table, 12), 0)->icon().pixmap(48).toImage();
    QVERIFY(red != purple);
  }

  void graspabilityFollowsTheGripperOpening() {
    const double open = task::EngineSettings{}.open_width_m;
    QCOMPARE(open, 0.10);
    TaskPanel panel(cell_);
    const auto graspable = [&](const char* name) {
      const task::ObjectInfo* o = cell_.findObject(name);
      const bool in_table = panel.objectTable()
                                ->item(rowOf(panel.objectTable(), o->id), 0)
                                ->data(TaskPanel::kGraspableRole)
                                .toBool();
      if (in_table != TaskPanel::fitsGripper(*o, open))
        qFatal("table and rule disagree");
      return in_table;
    };
    QVERIFY(!graspable("cereal-box"));  // 120 mm at its narrowest
    QVERIFY(!graspable("flower-pot"));  // 140 mm diameter
    QVERIFY(graspable("juice-box"));    // 40 mm
    QVERIFY(graspable("blue-mug"));     // 78 mm: fits with the 10 mm clearance
    QVERIFY(graspable("book"));         // across its 30 mm spine
    // The rule's edge: narrowest extent < opening − 1 cm.
    task::ObjectInfo edge;
    edge.size_m = {0.2, 0.09, 0.1};
    QVERIFY(!TaskPanel::fitsGripper(edge, open));
    edge.size_m.y() = 0.089;
    QVERIFY(TaskPanel::fitsGripper(edge, open));
    QCOMPARE(TaskPanel::narrowestWidth(edge), 0.089);
  }

  void filterByIdOrNameSelects() {
    TaskPanel panel(cell_);
    QTableWidget* table = panel.objectTable();
    panel.filterField()->setText(QStringLiteral("1"));
    QCOMPARE(panel.choice().object, QStringLiteral("juice-box"));
    QVERIFY(!table->isRowHidden(rowOf(table, 1)));
    QVERIFY(!table->isRowHidden(rowOf(table, 15)));  // IDs starting with 1 stay listed
    QVERIFY(table->isRowHidden(rowOf(table, 2)));

    panel.filterField()->setText(QStringLiteral("sponge"));
    QCOMPARE(panel.choice().object, QStringLiteral("yellow-sponge"));
    panel.filterField()->setText(QStringLiteral("juice"));
    QCOMPARE(panel.choice().object, QStringLiteral("juice-box"));
    QVERIFY(table->isRowHidden(rowOf(table, 2)));

    // Several matches and none exact: nothing chosen behind the operator's back.
    panel.filterField()->setText(QStringLiteral("box"));
    QVERIFY(panel.choice().object.isEmpty() ||
            panel.choice().object.contains(QStringLiteral("box")));
    panel.filterField()->setText(QStringLiteral("xyz"));
    QVERIFY(panel.choice().object.isEmpty());
    panel.filterField()->clear();
    for (int row = 0; row < table->rowCount(); ++row)
      QVERIFY(!table->isRowHidden(row));
  }

  void unknownIdsAreReportedNotThrown() {
    TaskPanel panel(cell_);
    QString error;
    QVERIFY(panel.selectObject(QStringLiteral("tea-tin"), &error));
    QVERIFY(!panel.selectObject(QStringLiteral("xyz"), &error));
    QCOMPARE(error, QStringLiteral("no object 'xyz' in the object database"));
    QCOMPARE(panel.choice().object, QStringLiteral("tea-tin"));  // unchanged
    QVERIFY(!panel.selectObject(QStringLiteral("99"), &error));
    QVERIFY(error.contains(QStringLiteral("'99'")));
    QVERIFY(!panel.selectPlace(QStringLiteral("moon"), &error));
    QVERIFY(error.contains(QStringLiteral("'moon'")));

    QVERIFY(!panel.select(TaskChoice{QStringLiteral("to-human"), QStringLiteral("nope"), QString()},
                          &error));
    QVERIFY(error.contains(QStringLiteral("'nope'")));
    QCOMPARE(panel.choice().task, QStringLiteral("to-human"));  // the valid part applied
    QVERIFY(!panel.select(TaskChoice{QStringLiteral("sideways"), QString(), QString()}, &error));
    QVERIFY(error.contains(QStringLiteral("sideways")));

    QVERIFY(panel.select(TaskChoice{QStringLiteral("from-human"), QStringLiteral("12"),
                                    QStringLiteral("Conveyor")}));
    QCOMPARE(panel.choice(), (TaskChoice{QStringLiteral("from-human"), QStringLiteral("purple-box"),
                                         QStringLiteral("conveyor")}));
  }

  void startEmitsTheChoice() {
    TaskPanel panel(cell_);
    QSignalSpy spy(&panel, &TaskPanel::startRequested);
    QVERIFY(panel.setTask(QStringLiteral("from-human")));
    QVERIFY(panel.selectObject(QStringLiteral("red-cube")));
    QVERIFY(panel.selectPlace(QStringLiteral("2")));
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QToolButton* start = buttonOf(&panel, panel.startAction());
    QVERIFY(start);
    QTest::mouseClick(start, Qt::LeftButton);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).value<TaskChoice>(),
             (TaskChoice{QStringLiteral("from-human"), QStringLiteral("red-cube"),
                         QStringLiteral("workspace")}));

    // To the human: the place does not apply.
    QVERIFY(panel.setTask(QStringLiteral("to-human")));
    QVERIFY(!panel.placeTable()->parentWidget()->isEnabled());
    panel.startAction()->trigger();
    QCOMPARE(spy.count(), 2);
    QCOMPARE(spy.at(1).at(0).value<TaskChoice>(),
             (TaskChoice{QStringLiteral("to-human"), QStringLiteral("red-cube"), QString()}));
    // No object chosen: the scenario's.
    QVERIFY(panel.selectObject(QString()));
    panel.startAction()->trigger();
    QVERIFY(spy.at(2).at(0).value<TaskChoice>().object.isEmpty());
  }

  void buttonsFollowTheSessionState() {
    TaskPanel panel(cell_);
    QSignalSpy start(&panel, &TaskPanel::startRequested);
    QSignalSpy pause(&panel, &TaskPanel::pauseRequested);
    QSignalSpy resume(&panel, &TaskPanel::resumeRequested);
    QSignalSpy abort(&panel, &TaskPanel::abortRequested);
    const auto enabled = [&](bool s, bool p, bool a) {
      return panel.startAction()->isEnabled() == s && panel.pauseAction()->isEnabled() == p &&
             panel.abortAction()->isEnabled() == a;
    };
    QVERIFY(enabled(true, false, false));  // Idle
    panel.pauseAction()->trigger();
    panel.abortAction()->trigger();
    QCOMPARE(pause.count() + abort.count(), 0);

    panel.setSessionState(SessionState::Running);
    QVERIFY(enabled(false, true, true));
    QCOMPARE(panel.pauseAction()->text(), QStringLiteral("Pause"));
    QVERIFY(!panel.objectTable()->isEnabled());  // the choice is fixed while it runs
    panel.startAction()->trigger();
    QCOMPARE(start.count(), 0);
    panel.pauseAction()->trigger();
    QCOMPARE(pause.count(), 1);
    QCOMPARE(resume.count(), 0);

    panel.setSessionState(SessionState::Paused);
    QVERIFY(enabled(false, true, true));
    QCOMPARE(panel.pauseAction()->text(), QStringLiteral("Resume"));
    panel.pauseAction()->trigger();
    QCOMPARE(resume.count(), 1);
    QCOMPARE(pause.count(), 1);
    panel.abortAction()->trigger();
    QCOMPARE(abort.count(), 1);

    panel.setSessionState(SessionState::Finished);
    QVERIFY(enabled(true, false, false));
    QVERIFY(panel.objectTable()->isEnabled());
    panel.startAction()->trigger();
    QCOMPARE(start.count(), 1);
  }

  void shortcutsTriggerTheActions() {
    QWidget window;
    auto* layout = new QVBoxLayout(&window);
    auto* panel = new TaskPanel(cell_, &window);
    layout->addWidget(panel);
    QCOMPARE(panel->startAction()->shortcut(), QKeySequence(Qt::Key_F5));
    QCOMPARE(panel->pauseAction()->shortcut(), QKeySequence(Qt::Key_F6));
    QCOMPARE(panel->abortAction()->shortcut(), QKeySequence(Qt::Key_F8));
    QCOMPARE(panel->startAction()->shortcutContext(), Qt::WindowShortcut);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QSignalSpy start(panel, &TaskPanel::startRequested);
    QSignalSpy pause(panel, &TaskPanel::pauseRequested);
    QSignalSpy resume(panel, &TaskPanel::resumeRequested);
    QSignalSpy abort(panel, &TaskPanel::abortRequested);

    QTest::keyClick(panel->objectTable(), Qt::Key_F5);
    QCOMPARE(start.count(), 1);
    QTest::keyClick(panel, Qt::Key_F6);  // disabled while idle
    QCOMPARE(pause.count(), 0);
    panel->setSessionState(SessionState::Running);
    QTest::keyClick(panel, Qt::Key_F6);
    QCOMPARE(pause.count(), 1);
    panel->setSessionState(SessionState::Paused);
    QTest::keyClick(panel->filterField(), Qt::Key_F6);
    QCOMPARE(resume.count(), 1);
    QTest::keyClick(panel, Qt::Key_F8);
    QCOMPARE(abort.count(), 1);
    QTest::keyClick(panel, Qt::Key_F5);  // disabled while paused
    QCOMPARE(start.count(), 1);
  }

  void connectionPaneListsEveryScenario() {
    ConnectionPane pane;
    const std::vector<std::string> names = sim::scenarioNames();
    QVERIFY(names.size() >= 20);
    QCOMPARE(pane.scenarioBox()->count(), int(names.size()));
    for (const std::string& name : names)
      QVERIFY2(pane.scenarioBox()->findData(QString::fromStdString(name)) >= 0, name.c_str());
    // The default is natural-giver, and its description is shown.
    QCOMPARE(pane.config().scenario, QStringLiteral("natural-giver"));
    QVERIFY(pane.scenarioReadable());
    const sim::Scenario s = sim::loadScenario("natural-giver");
    QVERIFY(pane.scenarioDescription().contains(QString::fromStdString(s.description)));
    QVERIFY(pane.seedBox()->specialValueText().contains(QString::number(s.seed)));
  }

  void connectionPaneRoundTripsAConfig() {
    ConnectionPane pane;
    QSignalSpy changed(&pane, &ConnectionPane::configChanged);
    SessionConfig c;
    c.scenario = QStringLiteral("sudden-jump");
    c.seed = 42;
    c.perception = runner::PerceptionMode::Truth;
    c.speed = 5.0;
    c.overview_hz = 4.0;
    c.robot_host = QStringLiteral("robot.local");
    c.robot_port = 4242;
    c.task = QStringLiteral("to-human");  // not the pane's: passes through
    c.object = QStringLiteral("book");
    c.place = QStringLiteral("conveyor");
    pane.setConfig(c);
    QCOMPARE(changed.count(), 0);
    const auto same = [](const SessionConfig& a, const SessionConfig& b) {
      return a.connection == b.connection && a.scenario == b.scenario && a.seed == b.seed &&
             a.perception == b.perception && a.speed == b.speed && a.overview_hz == b.overview_hz &&
             a.robot_host == b.robot_host && a.robot_port == b.robot_port && a.task == b.task &&
             a.object == b.object && a.place == b.place;
    };
    QVERIFY(same(pane.config(), c));

    c.seed.reset();
    c.speed = 0.0;  // as fast as possible
    c.perception = runner::PerceptionMode::Vision;
    c.connection = console::Connection::RobotOverTcp;
    pane.setConfig(c);
    QVERIFY(same(pane.config(), c));
    c.speed = 0.5;              // not a preset: kept as its own entry
    c.seed = 7'000'000'000ULL;  // beyond the spin box: passes through
    pane.setConfig(c);
    QVERIFY(same(pane.config(), c));

    // The operator's edits show in config() and are announced.
    pane.setConfig(SessionConfig{});
    pane.speedBox()->setCurrentIndex(pane.speedBox()->findData(2.0));
    QCOMPARE(pane.config().speed, 2.0);
    pane.seedBox()->setValue(3);
    QCOMPARE(pane.config().seed, std::optional<std::uint64_t>(3));
    QCOMPARE(changed.count(), 2);
  }

  void robotOverTcpIsShownButNotUsable() {
    ConnectionPane pane;
    QList<QRadioButton*> radios = pane.findChildren<QRadioButton*>();
    QCOMPARE(radios.size(), qsizetype(2));
    for (QRadioButton* r : radios)
      if (r->text().contains(QStringLiteral("TCP")))
        QVERIFY(!r->isEnabled());
    for (QLineEdit* e : pane.findChildren<QLineEdit*>())
      if (e->parentWidget() != pane.seedBox())
        QVERIFY(!e->isEnabled());
  }

  void unreadableScenarioIsShownNotThrown() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("broken.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{ \"format\": 1, \"name\": ");
    f.close();
    ConnectionPane pane;
    SessionConfig c;
    c.scenario = path;
    pane.setConfig(c);
    QVERIFY(!pane.scenarioReadable());
    QVERIFY2(pane.scenarioDescription().contains(QStringLiteral("broken.json")),
             qPrintable(pane.scenarioDescription()));
    QCOMPARE(pane.config().scenario, path);
    // Back to a good one: readable again.
    pane.scenarioBox()->setCurrentIndex(pane.scenarioBox()->findData(QStringLiteral("obstacle")));
    QVERIFY(pane.scenarioReadable());
  }
};

QTEST_MAIN(TestConsoleTaskPanel)
#include "test_console_task_panel.moc"
