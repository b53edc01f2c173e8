#pragma once
// Where the robot is (issue 5): the embedded simulation (scenario, seed, perception, speed)
// or, in a later issue, a robot over TCP (host and port shown, not yet usable). Edits the
// SessionConfig's connection fields only; the task fields belong to the TaskPanel and pass
// through config() untouched.

#include <QString>
#include <QWidget>

#include "gui/session/session_config.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QRadioButton;
class QSpinBox;

namespace handover::console {

class ConnectionPane : public QWidget {
  Q_OBJECT

 public:
  explicit ConnectionPane(QWidget* parent = nullptr);

  /// The last setConfig's values with the pane's fields as the operator left them.
  SessionConfig config() const;
  /// Shows `config` (no configChanged). A scenario not among resources/scenarios (a path) is
  /// added to the list; a speed not among the presets is added as its own entry.
  void setConfig(const SessionConfig& config);

  /// The description shown for the chosen scenario, or the reason it could not be read.
  QString scenarioDescription() const;
  bool scenarioReadable() const { return scenario_ok_; }

  // The parts, for tests.
  QComboBox* scenarioBox() const { return scenario_; }
  QSpinBox* seedBox() const { return seed_; }
  QComboBox* perceptionBox() const { return perception_; }
  QComboBox* speedBox() const { return speed_; }

 signals:
  /// The operator changed a field (not emitted by setConfig).
  void configChanged();

 private:
  void showScenario(const QString& name_or_path);
  void edited();

  SessionConfig base_;  ///< Fields this pane does not show (task, overview rate) pass through.
  bool setting_ = false;
  bool scenario_ok_ = false;

  QRadioButton* embedded_ = nullptr;
  QRadioButton* tcp_ = nullptr;
  QComboBox* scenario_ = nullptr;
  QLabel* description_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QComboBox* perception_ = nullptr;
  QComboBox* speed_ = nullptr;
  QLineEdit* host_ = nullptr;
  QSpinBox* port_ = nullptr;
};

}  // namespace handover::console
