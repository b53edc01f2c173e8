#include "gui/app/window_panes.h"

#include <QDockWidget>
#include <QGridLayout>
#include <QLabel>
#include <QStatusBar>
#include <QVBoxLayout>

#include "gui/app/main_window.h"
#include "gui/widgets/camera_pane.h"
#include "gui/widgets/connection_pane.h"
#include "gui/widgets/force_plot.h"
#include "gui/widgets/log_pane.h"
#include "gui/widgets/parameters_pane.h"
#include "gui/widgets/phase_strip.h"
#include "gui/widgets/task_panel.h"
#include "gui/widgets/tracking_error_plot.h"

namespace handover::console {
namespace {

QDockWidget* dock(QMainWindow& window, const QString& title, const QString& name, QWidget* content,
                  Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, &window);
  d->setObjectName(name);  // saveState() keys docks by object name
  d->setWidget(content);
  window.addDockWidget(area, d);
  return d;
}

/// The camera panes in a 2×2 grid (raw above, processed and overview below).
QWidget* cameraGrid(QWidget* parent, std::array<CameraPane*, kPaneCount>& cameras) {
  auto* central = new QWidget(parent);
  auto* grid = new QGridLayout(central);
  grid->setContentsMargins(2, 2, 2, 2);
  grid->setSpacing(2);
  const auto at = [&](Pane pane) -> CameraPane*& { return cameras[static_cast<int>(pane)]; };
  // The titles keep MainWindow's translation context (translations/*.ts).
  at(Pane::EyeRgb) = new CameraPane(MainWindow::tr("Eye-in-hand RGB"), central);
  at(Pane::EyeDepth) = new CameraPane(MainWindow::tr("Eye-in-hand depth"), central);
  at(Pane::Processed) = new CameraPane(MainWindow::tr("Processed"), central);
  at(Pane::Overview) = new CameraPane(MainWindow::tr("Overview camera"), central);
  at(Pane::Overview)
      ->setPlaceholder(MainWindow::tr("The overview camera exists in the simulation only"));
  grid->addWidget(cameras[0], 0, 0);
  grid->addWidget(cameras[1], 0, 1);
  grid->addWidget(cameras[2], 1, 0);
  grid->addWidget(cameras[3], 1, 1);
  central->setMinimumSize(2 * 280, 2 * 210);  // two 4:3 panes a row, readable
  return central;
}

}  // namespace

WindowPanes layOutPanes(QMainWindow& window, const task::Workcell& workcell) {
  WindowPanes p;
  QWidget* central = cameraGrid(&window, p.cameras);
  auto* column = new QWidget(&window);
  auto* v = new QVBoxLayout(column);
  v->setContentsMargins(0, 0, 0, 0);
  p.message_bar = new QLabel(column);
  p.message_bar->setObjectName("messageBar");
  p.message_bar->setWordWrap(true);
  p.message_bar->hide();
  v->addWidget(p.message_bar);
  p.phases = new PhaseStrip(column);
  v->addWidget(p.phases);
  v->addWidget(central, 1);
  window.setCentralWidget(column);

  p.task = new TaskPanel(workcell, &window);
  p.connection = new ConnectionPane(&window);
  p.parameters = new ParametersPane(&window);
  p.parameters->setMinimumWidth(420);  // labels and values side by side, no scrolling
  p.log = new LogPane(&window);
  p.error_plot = new TrackingErrorPlot(&window);
  p.force_plot = new ForcePlot(&window);

  QDockWidget* task_dock =
      dock(window, MainWindow::tr("Task"), "TaskDock", p.task, Qt::LeftDockWidgetArea);
  QDockWidget* connection_dock = dock(window, MainWindow::tr("Connection"), "ConnectionDock",
                                      p.connection, Qt::LeftDockWidgetArea);
  window.tabifyDockWidget(task_dock, connection_dock);
  task_dock->raise();
  dock(window, MainWindow::tr("Parameters"), "ParametersDock", p.parameters,
       Qt::RightDockWidgetArea);
  QDockWidget* error_dock = dock(window, MainWindow::tr("Tracking error"), "TrackingErrorDock",
                                 p.error_plot, Qt::BottomDockWidgetArea);
  QDockWidget* force_dock = dock(window, MainWindow::tr("Force / torque"), "ForceDock",
                                 p.force_plot, Qt::BottomDockWidgetArea);
  window.splitDockWidget(error_dock, force_dock, Qt::Horizontal);
  QDockWidget* log_dock =
      dock(window, MainWindow::tr("Log"), "LogDock", p.log, Qt::BottomDockWidgetArea);
  window.tabifyDockWidget(force_dock, log_dock);
  force_dock->raise();

  p.state_label = new QLabel(&window);
  window.statusBar()->addPermanentWidget(p.state_label);
  return p;
}

}  // namespace handover::console
