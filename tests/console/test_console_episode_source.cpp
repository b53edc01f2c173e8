// The console's seam to the robot: EngineSession runs on any runner::EpisodeSource, not only on
// the embedded simulation. A scripted source — a still robot that is only a clock, a pose and a
// grey camera, perception that sees nothing, the real engine on top — stands in for the robot
// over TCP of issue 19: the session must step it, show its frames, overview and vision masks,
// route the operator's abort and stop to it, and report the end it measured.

#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <atomic>
#include <memory>

#include "engine/control/arm_model.h"
#include "engine/vision/wrist/wrist_model_detector.h"
#include "gui/session/engine_session.h"
#include "session_worker.h"

using namespace handover;
using namespace handover::console;

namespace {

constexpr int kWidth = 160, kHeight = 120;  // a small camera: cheap, and room for the marks

/// What the test reads back after the source is gone (the session owns and destroys it).
struct Script {
  int cycles = 250;  ///< step() ends the episode after this many (1 s at 4 ms).
  std::atomic<int> starts{0}, steps{0}, finishes{0}, cancels{0}, stops{0}, overviews{0};
};

/// A robot that holds wherever it is: state at the engine's clock, a grey frame at 30 Hz.
class StillLink : public RobotLink {
 public:
  explicit StillLink(const control::ArmModel& model) {
    control::ArmData arm;
    control::forwardKinematics(model, arm, model.home_q);
    state_.q = model.home_q;
    state_.T_world_tcp = arm.T_world_tcp;
    state_.gripper_width_m = 0.1;
    bgr_ = cv::Mat(kHeight, kWidth, CV_8UC3, cv::Scalar(100, 100, 100));
    depth_ = cv::Mat1f(kHeight, kWidth, 1.0f);
  }
  double now_s = 0.0;

  bool readState(RobotState& state) override {
    state_.stamp_s = now_s;
    state = state_;
    return true;
  }
  bool readFrame(CameraFrame& frame) override {
    if (now_s - last_frame_s_ < 1.0 / 30.0)
      return false;
    last_frame_s_ = now_s;
    frame.stamp_s = now_s;
    frame.intrinsics.width = kWidth;
    frame.intrinsics.height = kHeight;
    frame.intrinsics.fx = frame.intrinsics.fy = 525.0 * kWidth / 640.0;
    frame.intrinsics.cx = (kWidth - 1) / 2.0;
    frame.intrinsics.cy = (kHeight - 1) / 2.0;
    frame.bgr = bgr_;
    frame.depth_m = depth_;
    return true;
  }
  std::optional<Skeleton> readSkeleton() override { return std::nullopt; }
  void sendMotion(const MotionCommand&) override {}
  void sendGripper(const GripperCommand&) override {}
  void protectiveStop() override {}
  std::string describe() const override { return "scripted still robot"; }

 private:
  RobotState state_;
  cv::Mat bgr_;
  cv::Mat1f depth_;
  double last_frame_s_ = -1.0;
};

class NothingSeen : public perception::Perception {
 public:
  const perception::Percept& perceive(const perception::Request&,
                                      const CameraFrame& frame) override {
    out_.stamp_s = frame.stamp_s;
    out_.T_world_camera = frame.T_world_camera;
    out_.packet.status = vision::VisionStatus::Lost;
    out_.reason = "scripted: nothing here";
    return out_;
  }
  void reset() override {}

 private:
  perception::Percept out_;
};

class ScriptedSource : public runner::EpisodeSource {
 public:
  explicit ScriptedSource(std::shared_ptr<Script> script)
      : script_(std::move(script)),
        model_(control::loadArmModel(control::defaultArmModelPath())),
        link_(model_),
        engine_(link_, perception_, model_,
                control::loadGripperModel(control::defaultGripperModelPath()),
                task::loadWorkcell().geometry) {
    spec_.kind = task::TaskKind::FromHuman;
    spec_.object.id = 7;
    spec_.object.name = "scripted box";
    spec_.object.size_m = Eigen::Vector3d(0.06, 0.06, 0.12);
    spec_.place.id = 1;
    spec_.place.name = "table-spot";
    // The wrist model's hand mask, as a vision pipeline would give it: the processed view
    // must tint it.
    hand_.hand_mask = cv::Mat1b(kHeight, kWidth, static_cast<unsigned char>(0));
    hand_.hand_mask(cv::Rect(10, 10, 30, 20)).setTo(255);
  }

  void start() override {
    ++script_->starts;
    engine_.start(spec_, link_.now_s);
  }
  bool step() override {
    link_.now_s += engine_.settings().control_period_s;
    engine_.update(link_.now_s);
    return !engine_.finished() && ++script_->steps < script_->cycles;
  }
  runner::EpisodeEnd finish() override {
    ++script_->finishes;
    runner::EpisodeEnd end;
    end.engine = engine_.outcome();
    if (!end.engine.finished) {
      end.engine.finished = true;
      end.engine.failure = "timeout";
      end.engine.detail = "the script ended";
    }
    end.final_error_m = 0.0123;
    RobotState state;
    link_.readState(state);
    end.state_at_end = state;
    state.T_world_tcp.translation().x() += 0.003;  // the robot crept 3 mm after the end
    end.state_settled = state;
    return end;
  }
  void cancel() override {
    ++script_->cancels;
    engine_.cancel();
  }
  void emergencyStop() override {
    ++script_->stops;
    engine_.emergencyStop(link_.now_s);
  }
  double now_s() const override { return link_.now_s; }
  const task::TaskSpec& task() const override { return spec_; }
  const task::Engine& engine() const override { return engine_; }
  task::EventQueue drainEvents() override { return engine_.drainEvents(); }
  bool renderOverview(RgbdFrame& frame) override {
    ++script_->overviews;
    frame.stamp_s = link_.now_s;
    frame.bgr = cv::Mat(24, 32, CV_8UC3, cv::Scalar(0, 200, 0));
    return true;
  }
  runner::VisionDetections visionDetections() const override { return {&hand_, nullptr}; }

 private:
  std::shared_ptr<Script> script_;
  control::ArmModel model_;
  StillLink link_;
  NothingSeen perception_;
  task::Engine engine_;
  task::TaskSpec spec_;
  vision::WristDetection hand_;
};

/// The session on its own thread, as in the window, on scripted sources.
struct Worker : test::SessionWorker {
  std::shared_ptr<Script> script;
  Worker() : Worker(std::make_shared<Script>()) {}

 private:
  explicit Worker(std::shared_ptr<Script> s)
      : test::SessionWorker(
            [s](const SessionConfig&) { return std::make_unique<ScriptedSource>(s); }),
        script(std::move(s)) {}
};

SessionConfig fast() {
  SessionConfig c;
  c.speed = 0.0;
  c.overview_hz = 10.0;
  return c;
}

}  // namespace

class TestConsoleEpisodeSource : public QObject {
  Q_OBJECT

 private slots:
  void sessionRunsAScriptedSource() {
    Worker w;
    QSignalSpy started(w.session, &EngineSession::episodeStarted);
    QSignalSpy finished(w.session, &EngineSession::episodeFinished);
    w.start(fast());
    QVERIFY(finished.wait(30000));
    QCOMPARE(started.count(), 1);
    QCOMPARE(finished.first().at(1).toString(), QString("timeout"));
    QCOMPARE(w.script->starts.load(), 1);
    QCOMPARE(w.script->finishes.load(), 1);
    QCOMPARE(w.script->steps.load(), w.script->cycles);

    SessionUpdate u;
    w.store.take(u);
    QCOMPARE(w.store.state(), SessionState::Finished);
    // One plot sample per control cycle the source stepped, on the source's clock.
    QCOMPARE(int(u.samples.size()), w.script->cycles);
    QVERIFY(!u.samples_dropped);
    QVERIFY(std::abs(u.samples.back().t_s - w.script->cycles * 0.004) < 1e-9);
    // The end as the source measured it.
    QVERIFY(u.outcome);
    QCOMPARE(u.outcome->failure, std::string("timeout"));
    QCOMPARE(*u.outcome->final_error_m, 0.0123);
    QVERIFY(std::abs(u.outcome->tcp_drift_after_end_m - 0.003) < 1e-9);
    // The parameters: the engine's phase and the source's task.
    QVERIFY(u.parameters);
    QVERIFY(!u.parameters->phase.empty());
    QVERIFY2(QString::fromStdString(u.parameters->task).contains("scripted box"),
             u.parameters->task.c_str());
    QCOMPARE(u.parameters->vision_status, std::string("lost"));

    // The source's camera, its overview and its vision masks reached the panes.
    const auto pane = [&](Pane p) -> const QImage& {
      const auto& image = u.panes[static_cast<int>(p)];
      static const QImage none;
      return image ? image->image : none;
    };
    QCOMPARE(pane(Pane::EyeRgb).size(), QSize(kWidth, kHeight));
    QCOMPARE(pane(Pane::EyeRgb).pixel(80, 30), qRgb(100, 100, 100));
    QCOMPARE(pane(Pane::EyeDepth).size(), QSize(kWidth, kHeight));
    QVERIFY(w.script->overviews.load() >= 2);  // at the start and at 10 Hz of the clock
    QCOMPARE(pane(Pane::Overview).size(), QSize(32, 24));
    QCOMPARE(pane(Pane::Overview).pixel(5, 5), qRgb(0, 200, 0));
    const QImage& processed = pane(Pane::Processed);
    QCOMPARE(processed.size(), QSize(kWidth, kHeight));
    const QRgb in_hand = processed.pixel(20, 15), outside = processed.pixel(120, 25);
    QVERIFY2(qRed(in_hand) > 140 && qGreen(in_hand) < 80, qPrintable(QString::number(in_hand, 16)));
    QCOMPARE(outside, qRgb(50, 50, 50));  // dimmed grey, untinted
  }

  void abortAndStopReachTheSource() {
    Worker w;
    w.script->cycles = 1'000'000;  // it would run for an hour: only the operator ends it
    QSignalSpy finished(w.session, &EngineSession::episodeFinished);
    SessionConfig c = fast();
    c.speed = 1.0;
    w.start(c);
    QTRY_VERIFY_WITH_TIMEOUT(w.session->running() && w.script->steps.load() > 10, 30000);
    w.session->requestAbort();
    QTRY_COMPARE_WITH_TIMEOUT(w.script->cancels.load(), 1, 5000);
    QVERIFY(finished.isEmpty());  // a cancel runs its safe end first
    w.session->requestEmergencyStop();
    QVERIFY(finished.wait(5000));
    QCOMPARE(w.script->stops.load(), 1);
    QCOMPARE(w.script->finishes.load(), 1);
    QCOMPARE(finished.first().at(1).toString(), QString("emergency_stop"));
  }

  void robotOverTcpIsRefusedByName() {
    // The default factory: the embedded simulation only, until issue 19.
    SessionStore store;
    QThread thread;
    auto* session = new EngineSession(store);
    session->moveToThread(&thread);
    QObject::connect(&thread, &QThread::finished, session, &QObject::deleteLater);
    thread.start();
    QSignalSpy failed(session, &EngineSession::startFailed);
    SessionConfig c;
    c.connection = Connection::RobotOverTcp;
    QMetaObject::invokeMethod(
        session, [session, c] { session->start(c); }, Qt::QueuedConnection);
    QVERIFY(failed.wait(5000));
    const QString message = failed.first().first().toString();
    QVERIFY2(message.contains("connection") && message.contains("TCP") &&
                 message.contains("not available"),
             qPrintable(message));
    QCOMPARE(store.state(), SessionState::Idle);
    thread.quit();
    thread.wait();
  }
};

QTEST_MAIN(TestConsoleEpisodeSource)
#include "test_console_episode_source.moc"
