// The console's parameter panel, phase strip and event log (issue 5): values in mm / deg with
// "—" for unknowns and the safety flags of 000 §3D; the phases of both flows of 000 Fig. 3
// with the current one highlighted and a history whose durations add up; a log that filters
// by severity and text, stays bounded and keeps batches in order.

#include <QComboBox>
#include <QHeaderView>
#include <QLineEdit>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QTreeWidget>
#include <cmath>
#include <numbers>

#include "engine/task/phases.h"
#include "gui/widgets/log_pane.h"
#include "gui/widgets/parameters_pane.h"
#include "gui/widgets/phase_strip.h"

using namespace handover;
using namespace handover::console;

namespace {

ParameterSnapshot fullSnapshot() {
  ParameterSnapshot p;
  p.stamp_s = 12.3456;
  p.phase = "track-object";
  p.task = "from-human object juice-box place shelf";
  p.vision_status = "ObjectSegmented";
  p.time_dif_s = 0.0334;
  p.target_seen = true;
  p.target_px = Eigen::Vector2d(320.4, 240.6);
  p.p_camera_target_m = Eigen::Vector3d(0.01, -0.02, 0.6);
  p.p_world_target_m = Eigen::Vector3d(0.5, -0.1, 0.8);
  p.hand_px = Eigen::Vector2d(300.0, 250.0);
  p.p_world_hand_m = Eigen::Vector3d(0.52, -0.12, 0.78);
  p.graspable = true;
  p.object_width_m = 0.07;
  p.zone = 2;
  p.visual_error_m = Eigen::Vector2d(0.012, -0.003);
  p.sf_body = true;
  p.sf_hand = false;
  p.sf_force = true;
  p.trip = "safety_body";
  p.verdict_reason = "body point 0.18 m from the tool";
  p.body_distance_m = 0.18;
  p.force_n = 31.24;
  p.force_limit_n = 25.0;
  p.speed_scale = 0.3;
  p.forbid_close = false;
  p.p_world_tcp_m = Eigen::Vector3d(0.4, -0.00001, 0.5);
  p.rpy_world_tcp_rad = Eigen::Vector3d(std::numbers::pi, 0.0, std::numbers::pi / 2);
  p.gripper_width_m = 0.085;
  p.gripper_force_n = 20.0;
  return p;
}

QTreeWidgetItem* rowLabelled(QTreeWidget* tree, const QString& label) {
  const QList<QTreeWidgetItem*> found =
      tree->findItems(label, Qt::MatchExactly | Qt::MatchRecursive, 0);
  return found.isEmpty() ? nullptr : found.front();
}

QStringList namesOf(const task::PhaseList& phases) {
  QStringList names;
  for (const auto& phase : phases)
    names << QString::fromUtf8(phase->name());
  return names;
}

ConsoleEvent makeEvent(task::EngineEvent::Kind kind, double stamp_s, std::string phase,
                       std::string text) {
  ConsoleEvent e;
  e.event.kind = kind;
  e.event.stamp_s = stamp_s;
  e.event.phase = std::move(phase);
  e.event.text = std::move(text);
  return e;
}

bool isBlue(QColor c) {
  return c.blue() > 150 && c.blue() > c.red() + 60;
}
bool isRed(QColor c) {
  return c.red() > 150 && c.green() < 90 && c.blue() < 90;
}

}  // namespace

class TestConsolePanels : public QObject {
  Q_OBJECT

 private slots:
  // ----- ParametersPane ----------------------------------------------------------------------

  void parametersInMillimetresAndDegrees() {
    ParametersPane pane;
    pane.setParameters(fullSnapshot());
    QCOMPARE(pane.valueText("target_world"), QString("500.0, -100.0, 800.0"));
    QCOMPARE(pane.valueText("target_camera"), QString("10.0, -20.0, 600.0"));
    QCOMPARE(pane.valueText("target_px"), QString("320, 241"));
    QCOMPARE(pane.valueText("hand_world"), QString("520.0, -120.0, 780.0"));
    QCOMPARE(pane.valueText("hand_px"), QString("300, 250"));
    QCOMPARE(pane.valueText("vision_status"), QString("ObjectSegmented"));
    QCOMPARE(pane.valueText("time_dif"), QString("33.4"));
    QCOMPARE(pane.valueText("graspable"), QString("yes"));
    QCOMPARE(pane.valueText("object_width"), QString("70.0"));
    QCOMPARE(pane.valueText("zone"), QString("2"));
    QCOMPARE(pane.valueText("visual_error"), QString("12.0, -3.0"));
    QCOMPARE(pane.valueText("body_distance"), QString("180.0"));
    QCOMPARE(pane.valueText("force"), QString("31.2 / 25.0"));
    QCOMPARE(pane.valueText("speed_scale"), QString("0.30"));
    // −0.01 mm rounds to 0.0, never "-0.0".
    QCOMPARE(pane.valueText("tcp_pose"), QString("400.0, 0.0, 500.0 / 180.0, 0.0, 90.0"));
    QCOMPARE(pane.valueText("grip_width"), QString("85.0"));
    QCOMPARE(pane.valueText("grip_force"), QString("20.0"));
    QCOMPARE(pane.valueText("phase"), QString("track-object"));
    QCOMPARE(pane.valueText("task"), QString("from-human object juice-box place shelf"));
    QCOMPARE(pane.valueText("stamp"), QString("12.346"));
    QCOMPARE(pane.valueText("no_such_key"), QString());
  }

  void parametersUnknownsShowDash() {
    const QString dash = QStringLiteral("—");
    ParametersPane pane;
    for (const QString& key : pane.keys())
      QCOMPARE(pane.valueText(key), dash);  // before any snapshot
    pane.setParameters(fullSnapshot());
    pane.setParameters(ParameterSnapshot{});  // nothing seen
    for (const char* key : {"target_px", "target_camera", "target_world", "hand_px", "hand_world",
                            "object_width", "zone", "visual_error", "body_distance",
                            "vision_status", "trip", "trip_reason", "phase", "task"})
      QVERIFY2(pane.valueText(key) == dash, key);
    QCOMPARE(pane.valueText("graspable"), QString("unknown"));
    QCOMPARE(pane.valueText("force"), QString("0.0 / —"));
    pane.setParameters(fullSnapshot());
    pane.clear();
    QCOMPARE(pane.valueText("target_world"), dash);
    QCOMPARE(pane.valueText("sf_body"), dash);
  }

  void parametersSafetyFlagsInColour() {
    ParametersPane pane;
    pane.resize(520, 900);
    pane.show();
    QVERIFY(QTest::qWaitForWindowExposed(&pane));
    ParameterSnapshot p = fullSnapshot();
    pane.setParameters(p);
    QCOMPARE(pane.valueText("sf_body"), QString("1"));
    QCOMPARE(pane.valueText("sf_hand"), QString("0"));
    QCOMPARE(pane.valueText("sf_force"), QString("1"));
    QCOMPARE(pane.valueText("trip"), QString("safety_body"));
    QCOMPARE(pane.valueText("trip_reason"), QString("body point 0.18 m from the tool"));

    auto* tree = pane.findChild<QTreeWidget*>();
    QVERIFY(tree != nullptr);
    QTreeWidgetItem* body = rowLabelled(tree, "SF_body");
    QTreeWidgetItem* hand = rowLabelled(tree, "SF_hand");
    QVERIFY(body != nullptr && hand != nullptr);
    // A tripped flag's cell is red on screen (sampled right of its text), a clear one is not.
    const auto cellColour = [&](QTreeWidgetItem* item) {
      const QRect cell = tree->visualItemRect(item);
      const int x = tree->header()->sectionPosition(1) + tree->header()->sectionSize(1) - 6;
      const QImage image = tree->viewport()->grab().toImage();
      return image.pixelColor(std::min(x, image.width() - 4), cell.center().y());
    };
    QVERIFY(isRed(cellColour(body)));
    QVERIFY(!isRed(cellColour(hand)));
    p.sf_body = false;
    p.sf_hand = true;
    pane.setParameters(p);
    QVERIFY(!isRed(cellColour(body)));
    QVERIFY(isRed(cellColour(hand)));
  }

  void parametersRelabelOnlyWhatChanged() {
    ParametersPane pane;
    auto* tree = pane.findChild<QTreeWidget*>();
    QVERIFY(tree != nullptr);
    ParameterSnapshot p = fullSnapshot();
    pane.setParameters(p);
    QSignalSpy changed(tree->model(), &QAbstractItemModel::dataChanged);
    pane.setParameters(p);
    QCOMPARE(changed.count(), 0);
    p.gripper_width_m = 0.05;
    pane.setParameters(p);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(pane.valueText("grip_width"), QString("50.0"));
  }

  // ----- PhaseStrip --------------------------------------------------------------------------

  void stripListsEveryPhaseOfBothFlows() {
    PhaseStrip strip;
    const QStringList to = namesOf(task::toHumanPhases());
    const QStringList from = namesOf(task::fromHumanPhases());
    const QStringList safe = namesOf(task::safeEndPhases());
    QVERIFY(to.contains("wait-take") && from.contains("wait-release") && safe.contains("stop"));
    QCOMPARE(strip.phases(PhaseStrip::Flow::ToHuman), to);
    QCOMPARE(strip.phases(PhaseStrip::Flow::FromHuman), from);
    QCOMPARE(strip.phases(PhaseStrip::Flow::SafeEnd), safe);
    for (const auto flow :
         {PhaseStrip::Flow::ToHuman, PhaseStrip::Flow::FromHuman, PhaseStrip::Flow::SafeEnd})
      for (const QString& name : strip.phases(flow))
        QVERIFY(!strip.chipRect(flow, name).isEmpty());
  }

  void stripHighlightsCurrentPhase() {
    PhaseStrip strip;
    strip.resize(2200, 500);
    strip.show();
    QVERIFY(QTest::qWaitForWindowExposed(&strip));
    strip.setTaskKind("from-human");
    QCOMPARE(strip.activeFlow(), PhaseStrip::Flow::FromHuman);
    strip.phaseChanged("raise", 0.0);
    strip.phaseChanged("find-object", 1.0);
    strip.phaseChanged("track-object", 2.5);
    QCOMPARE(strip.currentPhase(), QString("track-object"));
    using S = PhaseStrip::ChipState;
    const auto from = PhaseStrip::Flow::FromHuman;
    QCOMPARE(strip.chipState(from, "raise"), S::Done);
    QCOMPARE(strip.chipState(from, "find-object"), S::Done);
    QCOMPARE(strip.chipState(from, "track-object"), S::Current);
    QCOMPARE(strip.chipState(from, "approach"), S::Pending);
    // The other flow has a "raise" too; it is not the one running.
    QCOMPARE(strip.chipState(PhaseStrip::Flow::ToHuman, "raise"), S::Pending);

    const QImage image = strip.grab().toImage();
    const auto chipColour = [&](const QString& phase) {
      const QRect r = strip.chipRect(from, phase);
      return image.pixelColor(r.left() + 2, r.center().y());
    };
    QVERIFY(isBlue(chipColour("track-object")));
    QVERIFY(!isBlue(chipColour("approach")));
    QVERIFY(!isBlue(chipColour("raise")));
  }

  void stripHistoryDurationsSumToEpisode() {
    PhaseStrip strip;
    strip.setTaskKind("to-human");
    const QStringList names = namesOf(task::toHumanPhases());
    const double start = 100.0;
    double t = start;
    std::vector<double> expected;
    for (int i = 0; i < names.size(); ++i) {
      strip.phaseChanged(names[i].toStdString(), t);
      const double d = 0.5 + 0.25 * i;
      expected.push_back(d);
      t += d;
    }
    QCOMPARE(strip.history(), names);
    QVERIFY(!strip.durations().back().has_value());  // the last one still runs
    strip.finish(t, true, {});
    QVERIFY(strip.currentPhase().isEmpty());
    const auto durations = strip.durations();
    QCOMPARE(durations.size(), expected.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < durations.size(); ++i) {
      QVERIFY(durations[i].has_value());
      QVERIFY(std::abs(*durations[i] - expected[i]) < 1e-9);
      sum += *durations[i];
    }
    QVERIFY(std::abs(sum - (t - start)) < 1e-9);
    QVERIFY(strip.outcomeText().contains(QString::number(t - start, 'f', 2)));
    for (const QString& name : names)
      QCOMPARE(strip.chipState(PhaseStrip::Flow::ToHuman, name), PhaseStrip::ChipState::Done);
  }

  void stripShowsRetryTwice() {
    PhaseStrip strip;
    strip.setTaskKind("from-human");
    for (const auto& [phase, t] : std::vector<std::pair<std::string, double>>{
             {"raise", 0.0},
             {"find-object", 1.0},
             {"track-object", 2.0},
             {"approach", 4.0},
             {"track-object", 5.0},  // the hand moved away: track again
             {"approach", 7.0}})
      strip.phaseChanged(phase, t);
    QCOMPARE(strip.history(), (QStringList{"raise", "find-object", "track-object", "approach",
                                           "track-object", "approach"}));
    QCOMPARE(*strip.durations()[3], 1.0);
    auto* history = strip.findChild<QTreeWidget*>();
    QVERIFY(history != nullptr);
    QCOMPARE(history->topLevelItemCount(), 6);
    QVERIFY(history->topLevelItem(2)->text(4).isEmpty());
    QCOMPARE(history->topLevelItem(4)->text(4), QString("retry"));
    QCOMPARE(history->topLevelItem(4)->text(1), QString("track-object"));
    QCOMPARE(strip.chipState(PhaseStrip::Flow::FromHuman, "approach"),
             PhaseStrip::ChipState::Current);
  }

  void stripSafeEndAfterFailure() {
    PhaseStrip strip;
    strip.setTaskKind("to-human");
    strip.phaseChanged("raise", 0.0);
    strip.phaseChanged("find-object", 1.0);
    strip.phaseChanged("stop", 3.0);
    using S = PhaseStrip::ChipState;
    QCOMPARE(strip.chipState(PhaseStrip::Flow::ToHuman, "raise"), S::Done);
    QCOMPARE(strip.chipState(PhaseStrip::Flow::ToHuman, "find-object"), S::Failed);
    QCOMPARE(strip.chipState(PhaseStrip::Flow::SafeEnd, "stop"), S::Current);
    strip.phaseChanged("let-go", 3.5);
    strip.phaseChanged("back-away", 4.0);
    strip.finish(6.0, false, "not_found: no object on the table");
    QCOMPARE(strip.chipState(PhaseStrip::Flow::SafeEnd, "back-away"), S::Done);
    QVERIFY(strip.outcomeText().contains("not_found"));
    QVERIFY(strip.outcomeText().contains("6.00"));
  }

  void stripTaskKindFromPhaseWhenUnset() {
    PhaseStrip strip;
    strip.phaseChanged("raise", 0.0);  // both flows have it: still unknown
    QVERIFY(!strip.activeFlow().has_value());
    strip.phaseChanged("find-object", 1.0);
    strip.phaseChanged("to-object", 2.0);  // only to the human
    QCOMPARE(strip.activeFlow(), PhaseStrip::Flow::ToHuman);
    QCOMPARE(strip.chipState(PhaseStrip::Flow::ToHuman, "to-object"),
             PhaseStrip::ChipState::Current);
  }

  void stripBannerShowsAnnouncement() {
    PhaseStrip strip;
    strip.resize(1600, 500);
    strip.show();
    QVERIFY(QTest::qWaitForWindowExposed(&strip));
    strip.setAnnouncement("Please hold the object out to me.");
    QCOMPARE(strip.bannerText(), QString("Please hold the object out to me."));
    QVERIFY(!strip.bannerUrgent());
    QVERIFY(!isRed(strip.grab().toImage().pixelColor(12, 12)));
    strip.setAnnouncement("Stop. Something is in the way.", true);
    QCOMPARE(strip.bannerText(), QString("Stop. Something is in the way."));
    QVERIFY(strip.bannerUrgent());
    QVERIFY(isRed(strip.grab().toImage().pixelColor(12, 12)));
    strip.phaseChanged("raise", 0.0);
    strip.reset();
    QVERIFY(strip.bannerText().isEmpty());
    QVERIFY(strip.history().isEmpty());
    QVERIFY(strip.currentPhase().isEmpty());
    QCOMPARE(strip.findChild<QTreeWidget*>()->topLevelItemCount(), 0);
  }

  // ----- LogPane -----------------------------------------------------------------------------

  void logSeverityFilter() {
    using Kind = task::EngineEvent::Kind;
    LogPane log;
    log.appendEvents(
        {makeEvent(Kind::Status, 0.0, "", "task from-human object juice-box"),
         makeEvent(Kind::PhaseChanged, 0.0, "raise", "raise"),
         makeEvent(Kind::Announcement, 1.0, "find-object", "Please hold the object out to me."),
         makeEvent(Kind::Status, 4.25, "approach", "retry from track-object: hand moved"),
         makeEvent(Kind::SafetyTrip, 6.5, "approach", "safety_body: body too close"),
         makeEvent(Kind::Error, 6.5, "approach", "safety_body: body too close")});
    log.appendMessage(LogPane::Severity::Warning, 7.0, "unknown object 'xyz'");
    QCOMPARE(log.rowCount(), 7);
    QCOMPARE(log.visibleRowCount(), 7);
    QCOMPARE(log.visibleText(3, LogModel::Time), QString("4.250"));
    QCOMPARE(log.visibleText(3, LogModel::Severity), QString("warning"));
    QCOMPARE(log.visibleText(4, LogModel::Severity), QString("error"));
    QCOMPARE(log.visibleText(1, LogModel::Severity), QString("info"));
    QCOMPARE(log.visibleText(1, LogModel::Phase), QString("raise"));
    // The console's own message goes under the newest phase.
    QCOMPARE(log.visibleText(6, LogModel::Phase), QString("approach"));
    QCOMPARE(log.visibleText(6, LogModel::Text), QString("unknown object 'xyz'"));

    log.severityFilter()->setCurrentIndex(1);  // warnings and errors
    QCOMPARE(log.visibleRowCount(), 4);
    QCOMPARE(log.visibleText(0, LogModel::Time), QString("4.250"));
    log.severityFilter()->setCurrentIndex(2);  // errors only
    QCOMPARE(log.visibleRowCount(), 2);
    for (int row = 0; row < 2; ++row)
      QCOMPARE(log.visibleText(row, LogModel::Severity), QString("error"));
    log.severityFilter()->setCurrentIndex(0);
    QCOMPARE(log.visibleRowCount(), 7);
  }

  void logTextFilter() {
    using Kind = task::EngineEvent::Kind;
    LogPane log;
    log.appendEvents(
        {makeEvent(Kind::PhaseChanged, 0.0, "raise", "raise"),
         makeEvent(Kind::PhaseChanged, 1.0, "track-object", "track-object"),
         makeEvent(Kind::Status, 2.0, "approach", "retry from track-object: hand moved"),
         makeEvent(Kind::Status, 3.0, "approach", "success")});
    QTest::keyClicks(log.textFilter(), "RETRY");
    QCOMPARE(log.visibleRowCount(), 1);
    QCOMPARE(log.visibleText(0, LogModel::Time), QString("2.000"));
    log.textFilter()->setText("approach");  // the phase column counts too
    QCOMPARE(log.visibleRowCount(), 2);
    log.textFilter()->setText("track");
    QCOMPARE(log.visibleRowCount(), 2);
    log.severityFilter()->setCurrentIndex(1);  // both filters at once
    QCOMPARE(log.visibleRowCount(), 1);
    log.textFilter()->clear();
    log.severityFilter()->setCurrentIndex(0);
    QCOMPARE(log.visibleRowCount(), 4);
  }

  void logCapsItsRows() {
    using Kind = task::EngineEvent::Kind;
    LogPane log(nullptr, 100);
    QSignalSpy removed(log.view()->model(), &QAbstractItemModel::rowsRemoved);
    for (int i = 0; i < 1000; ++i)
      log.appendEvent(
          makeEvent(Kind::Status, i * 0.001, "track-object", "status " + std::to_string(i)));
    QVERIFY(log.rowCount() <= 100);
    QVERIFY(log.rowCount() >= 90);
    // Dropped in chunks, not one row per event.
    QVERIFY(removed.count() > 0);
    QVERIFY(removed.count() <= 100);
    const int n = log.visibleRowCount();
    QCOMPARE(log.visibleText(n - 1, LogModel::Text), QString("status 999"));
    QCOMPARE(log.visibleText(n - 1, LogModel::Time), QString("0.999"));
    for (int row = 1; row < n; ++row)
      QVERIFY(log.visibleText(row - 1, LogModel::Time).toDouble() <
              log.visibleText(row, LogModel::Time).toDouble());
    // A batch larger than the log keeps its newest.
    std::vector<ConsoleEvent> big;
    for (int i = 0; i < 250; ++i)
      big.push_back(makeEvent(Kind::Status, 10.0 + i, "", "big " + std::to_string(i)));
    log.appendEvents(big);
    QCOMPARE(log.rowCount(), 100);
    QCOMPARE(log.visibleText(0, LogModel::Text), QString("big 150"));
    QCOMPARE(log.visibleText(99, LogModel::Text), QString("big 249"));
    log.clear();
    QCOMPARE(log.rowCount(), 0);
  }

  void logBatchesKeepOrder() {
    using Kind = task::EngineEvent::Kind;
    LogPane log;
    log.appendEvent(makeEvent(Kind::PhaseChanged, 0.0, "raise", "raise"));
    QSignalSpy inserted(log.view()->model(), &QAbstractItemModel::rowsInserted);
    std::vector<ConsoleEvent> batch;
    for (int i = 0; i < 50; ++i)
      batch.push_back(makeEvent(Kind::Status, 1.0 + i * 0.01, "raise", "e" + std::to_string(i)));
    log.appendEvents(batch);
    QCOMPARE(inserted.count(), 1);  // one insertion for the batch
    QCOMPARE(inserted.front().at(1).toInt(), 1);
    QCOMPARE(inserted.front().at(2).toInt(), 50);
    QCOMPARE(log.rowCount(), 51);
    for (int i = 0; i < 50; ++i)
      QCOMPARE(log.visibleText(i + 1, LogModel::Text), QString("e%1").arg(i));
  }

  void logFollowsNewestUnlessScrolledUp() {
    using Kind = task::EngineEvent::Kind;
    LogPane log;
    log.resize(500, 300);
    log.show();
    QVERIFY(QTest::qWaitForWindowExposed(&log));
    const auto add = [&](int count, double t0) {
      std::vector<ConsoleEvent> batch;
      for (int i = 0; i < count; ++i)
        batch.push_back(makeEvent(Kind::Status, t0 + i, "raise", "line " + std::to_string(i)));
      log.appendEvents(batch);
      QCoreApplication::processEvents();
    };
    add(200, 0.0);
    QScrollBar* bar = log.view()->verticalScrollBar();
    QTRY_VERIFY(bar->maximum() > 0);
    QTRY_COMPARE(bar->value(), bar->maximum());
    QVERIFY(log.followsNewest());
    bar->setValue(0);  // the user scrolls up to read
    QVERIFY(!log.followsNewest());
    add(100, 200.0);
    QCoreApplication::processEvents();
    QCOMPARE(bar->value(), 0);
    bar->setValue(bar->maximum());  // back to the bottom: follows again
    QVERIFY(log.followsNewest());
    const int before = bar->maximum();
    add(100, 300.0);
    QTRY_VERIFY(bar->maximum() > before);
    QTRY_COMPARE(bar->value(), bar->maximum());
  }
};

QTEST_MAIN(TestConsolePanels)
#include "test_console_panels.moc"
