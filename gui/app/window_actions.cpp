#include "gui/app/window_actions.h"

#include <QAction>
#include <QActionGroup>
#include <QCoreApplication>
#include <QDockWidget>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>

#include "gui/app/main_window.h"
#include "gui/widgets/task_panel.h"
#include "voice/voice.h"

namespace handover::console {
namespace {

// The texts keep MainWindow's translation context (translations/*.ts).

QAction* emergencyStopAction(QMainWindow& window, QToolBar& bar) {
  // Always visible, always enabled, reachable from anywhere in the window: the operator of
  // 000 worked the robot by keyboard; Esc and F12 both stop it (Esc alone is easy to hit by
  // mistake in a dialog; F12 has no other use here).
  auto* stop = new QAction(MainWindow::tr("EMERGENCY STOP"), &window);
  stop->setObjectName("emergencyStopAction");
  stop->setShortcuts({QKeySequence(Qt::Key_Escape), QKeySequence(Qt::Key_F12)});
  stop->setShortcutContext(Qt::WindowShortcut);
  stop->setToolTip(MainWindow::tr("Stop the robot at once (Esc, F12)"));
  window.addAction(stop);
  bar.addAction(stop);
  if (QWidget* button = bar.widgetForAction(stop)) {
    button->setObjectName("emergencyStopButton");
    button->setStyleSheet(
        "QToolButton { background: #c62828; color: white; font-weight: bold; padding: 6px 14px;"
        " border-radius: 4px; } QToolButton:pressed { background: #8e0000; }");
  }
  return stop;
}

void fillTaskMenu(QMenu& menu, QMainWindow& window, TaskPanel& panel, QAction* stop) {
  menu.addAction(panel.startAction());
  menu.addAction(panel.pauseAction());
  menu.addAction(panel.abortAction());
  menu.addSeparator();
  // The task panel's choices from the keyboard too (its own texts, already translated); window
  // actions, so they work while the panel's dock is behind another tab.
  const auto panelText = [](const char* text) {
    return QCoreApplication::translate("handover::console::TaskPanel", text);
  };
  QAction* to_human = menu.addAction(panelText("To the human (bring an object)"));
  to_human->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
  QObject::connect(to_human, &QAction::triggered, &panel, [&panel] { panel.setTask("to-human"); });
  QAction* from_human = menu.addAction(panelText("From the human (take it, put it down)"));
  from_human->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_2));
  QObject::connect(from_human, &QAction::triggered, &panel,
                   [&panel] { panel.setTask("from-human"); });
  QAction* find = menu.addAction(panelText("Search by ID or name"));
  find->setShortcut(QKeySequence::Find);
  QObject::connect(find, &QAction::triggered, &panel, [&window, &panel] {
    if (auto* d = window.findChild<QDockWidget*>("TaskDock")) {
      d->show();
      d->raise();
    }
    panel.filterField()->setFocus(Qt::ShortcutFocusReason);
    panel.filterField()->selectAll();
  });
  menu.addSeparator();
  menu.addAction(stop);
  menu.addSeparator();
  QAction* quit = menu.addAction(MainWindow::tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  QObject::connect(quit, &QAction::triggered, &window, &QWidget::close);
}

void fillVoiceMenu(QMenu& menu, voice::Voice& voice, WindowActions& actions) {
  actions.mute = menu.addAction(MainWindow::tr("&Mute"));
  actions.mute->setObjectName("muteAction");
  actions.mute->setCheckable(true);
  actions.mute->setChecked(voice.settings().muted);
  actions.mute->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
  actions.mute->setToolTip(MainWindow::tr("Mute the robot's voice (Ctrl+M)"));
  QObject::connect(actions.mute, &QAction::toggled, &voice,
                   [&voice](bool muted) { voice.setMuted(muted); });
  menu.addSeparator();
  // The voice changes language at once; the window's texts with the next start (Qt widgets
  // are translated when they are built).
  actions.languages = new QActionGroup(&menu);
  const std::pair<const char*, QString> names[] = {{"en", QStringLiteral("English")},
                                                   {"de", QStringLiteral("Deutsch")},
                                                   {"ru", QStringLiteral("Русский")}};
  for (const auto& [code, name] : names) {
    QAction* a = menu.addAction(name);
    a->setCheckable(true);
    a->setChecked(voice.settings().language == QLatin1String(code));
    a->setData(QString::fromLatin1(code));
    actions.languages->addAction(a);
  }
  QObject::connect(actions.languages, &QActionGroup::triggered, &voice,
                   [&voice](QAction* a) { voice.setLanguage(a->data().toString()); });
}

}  // namespace

WindowActions addWindowActions(QMainWindow& window, TaskPanel& task_panel, voice::Voice& voice) {
  WindowActions actions;
  QToolBar* bar = window.addToolBar(MainWindow::tr("Operator"));
  bar->setObjectName("OperatorToolBar");
  bar->setMovable(false);
  bar->addAction(task_panel.startAction());
  bar->addAction(task_panel.pauseAction());
  bar->addAction(task_panel.abortAction());
  bar->addSeparator();
  actions.emergency_stop = emergencyStopAction(window, *bar);

  fillTaskMenu(*window.menuBar()->addMenu(MainWindow::tr("&Task")), window, task_panel,
               actions.emergency_stop);
  QMenu* view_menu = window.menuBar()->addMenu(MainWindow::tr("&View"));
  for (QDockWidget* d : window.findChildren<QDockWidget*>())
    view_menu->addAction(d->toggleViewAction());
  fillVoiceMenu(*window.menuBar()->addMenu(MainWindow::tr("V&oice")), voice, actions);
  bar->addAction(actions.mute);
  return actions;
}

}  // namespace handover::console
