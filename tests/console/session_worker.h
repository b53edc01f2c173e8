#pragma once
// The session on its own thread, as in the window: the console tests drive it from the test's
// (GUI) thread and read what it wrote into the store.

#include <QElapsedTimer>
#include <QThread>
#include <QtTest>

#include "gui/session/engine_session.h"
#include "gui/session/session_store.h"

namespace handover::console::test {

struct SessionWorker {
  SessionStore store;
  QThread thread;
  EngineSession* session = nullptr;

  /// Episodes from the connection the operator chose, or from `factory`.
  explicit SessionWorker(EngineSession::SourceFactory factory = {}) {
    session = factory ? new EngineSession(store, std::move(factory)) : new EngineSession(store);
    session->moveToThread(&thread);
    QObject::connect(&thread, &QThread::finished, session, &QObject::deleteLater);
    thread.start();
  }
  ~SessionWorker() {
    QMetaObject::invokeMethod(session, &EngineSession::shutdown, Qt::BlockingQueuedConnection);
    thread.quit();
    thread.wait();
  }
  SessionWorker(const SessionWorker&) = delete;
  SessionWorker& operator=(const SessionWorker&) = delete;

  void start(const SessionConfig& c) {
    QMetaObject::invokeMethod(
        session, [s = session, c] { s->start(c); }, Qt::QueuedConnection);
  }
  bool waitState(SessionState want, int timeout_ms) {
    QElapsedTimer t;
    t.start();
    while (store.state() != want) {
      if (t.elapsed() > timeout_ms)
        return false;
      QTest::qWait(5);
    }
    return true;
  }
};

}  // namespace handover::console::test
