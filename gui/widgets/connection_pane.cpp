#include "gui/widgets/connection_pane.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <cstdint>
#include <exception>
#include <limits>

#include "runner/scenario_catalogue.h"

namespace handover::console {
namespace {

constexpr int kNoSeed = -1;  ///< The seed box's special value: the scenario's own seed.
constexpr int kMaxSeed = std::numeric_limits<int>::max();

}  // namespace

ConnectionPane::ConnectionPane(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);

  embedded_ = new QRadioButton(tr("Embedded simulation"), this);
  embedded_->setChecked(true);
  auto* sim_box = new QGroupBox(this);
  auto* sim_form = new QFormLayout(sim_box);
  scenario_ = new QComboBox(sim_box);
  std::vector<std::string> names;
  try {
    names = runner::scenarioNames();
  } catch (const std::exception&) {
    // No scenario folder: the list stays empty and the description says so below.
  }
  for (const std::string& name : names)
    scenario_->addItem(QString::fromStdString(name), QString::fromStdString(name));
  sim_form->addRow(tr("Scenario"), scenario_);
  description_ = new QLabel(sim_box);
  description_->setWordWrap(true);
  description_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  sim_form->addRow(QString(), description_);
  seed_ = new QSpinBox(sim_box);
  seed_->setRange(kNoSeed, kMaxSeed);
  seed_->setValue(kNoSeed);
  seed_->setSpecialValueText(tr("scenario's"));
  seed_->setToolTip(tr("The simulation's random seed; the lowest value uses the scenario's"));
  sim_form->addRow(tr("Seed"), seed_);
  perception_ = new QComboBox(sim_box);
  perception_->addItem(tr("Vision (cameras)"), static_cast<int>(runner::PerceptionMode::Vision));
  perception_->addItem(tr("Ground truth (simulator)"),
                       static_cast<int>(runner::PerceptionMode::Truth));
  sim_form->addRow(tr("Perception"), perception_);
  speed_ = new QComboBox(sim_box);
  speed_->addItem(tr("Real time (×1)"), 1.0);
  speed_->addItem(tr("×2"), 2.0);
  speed_->addItem(tr("×5"), 5.0);
  speed_->addItem(tr("As fast as possible"), 0.0);
  sim_form->addRow(tr("Speed"), speed_);

  tcp_ = new QRadioButton(tr("Robot over TCP"), this);
  auto* tcp_box = new QGroupBox(this);
  auto* tcp_form = new QFormLayout(tcp_box);
  host_ = new QLineEdit(tcp_box);
  port_ = new QSpinBox(tcp_box);
  port_->setRange(1, 65535);
  tcp_form->addRow(tr("Host"), host_);
  tcp_form->addRow(tr("Port"), port_);
  auto* note = new QLabel(tr("A real robot over TCP arrives in a later version."), tcp_box);
  note->setWordWrap(true);
  tcp_form->addRow(note);
  // Present so the operator sees where it will be, not usable yet.
  tcp_->setEnabled(false);
  host_->setEnabled(false);
  port_->setEnabled(false);

  auto* group = new QButtonGroup(this);
  group->addButton(embedded_);
  group->addButton(tcp_);
  layout->addWidget(embedded_);
  layout->addWidget(sim_box);
  layout->addWidget(tcp_);
  layout->addWidget(tcp_box);
  layout->addStretch(1);

  connect(scenario_, &QComboBox::currentIndexChanged, this, [this] {
    showScenario(scenario_->currentData().toString());
    edited();
  });
  connect(seed_, &QSpinBox::valueChanged, this, &ConnectionPane::edited);
  connect(perception_, &QComboBox::currentIndexChanged, this, &ConnectionPane::edited);
  connect(speed_, &QComboBox::currentIndexChanged, this, &ConnectionPane::edited);
  connect(embedded_, &QRadioButton::toggled, this, &ConnectionPane::edited);
  connect(host_, &QLineEdit::textEdited, this, &ConnectionPane::edited);
  connect(port_, &QSpinBox::valueChanged, this, &ConnectionPane::edited);

  setConfig(SessionConfig{});
}

void ConnectionPane::edited() {
  if (!setting_)
    emit configChanged();
}

void ConnectionPane::showScenario(const QString& name_or_path) {
  if (name_or_path.isEmpty()) {
    scenario_ok_ = false;
    description_->setText(tr("No scenario found in the resources."));
    return;
  }
  try {
    const runner::ScenarioSummary s = runner::scenarioSummary(name_or_path.toStdString());
    scenario_ok_ = true;
    description_->setStyleSheet(QString());
    const QString details =
        tr("%1, object %2, seed %3; expected: %4")
            .arg(QString::fromStdString(s.task), QString::fromStdString(s.object))
            .arg(s.seed)
            .arg(QString::fromStdString(s.expected_outcome));
    description_->setText(s.description.empty()
                              ? details
                              : tr("%1\n%2").arg(QString::fromStdString(s.description), details));
    seed_->setSpecialValueText(tr("scenario's (%1)").arg(s.seed));
  } catch (const std::exception& e) {
    // The catalogue's error names file and field; any other failure is shown the same way.
    scenario_ok_ = false;
    description_->setStyleSheet(QStringLiteral("color: #b00020;"));
    description_->setText(tr("Cannot read this scenario: %1").arg(QString::fromUtf8(e.what())));
    seed_->setSpecialValueText(tr("scenario's"));
  }
}

QString ConnectionPane::scenarioDescription() const {
  return description_->text();
}

SessionConfig ConnectionPane::config() const {
  SessionConfig c = base_;
  c.connection = tcp_->isChecked() ? Connection::RobotOverTcp : Connection::EmbeddedSimulation;
  c.scenario = scenario_->currentData().toString();
  const int seed = seed_->value();
  if (seed == kNoSeed)
    c.seed.reset();
  else if (!(seed == kMaxSeed && base_.seed && *base_.seed > std::uint64_t(kMaxSeed)))
    c.seed = static_cast<std::uint64_t>(seed);  // else: a seed beyond the box passes through
  c.perception = static_cast<runner::PerceptionMode>(perception_->currentData().toInt());
  c.speed = speed_->currentData().toDouble();
  c.robot_host = host_->text();
  c.robot_port = static_cast<quint16>(port_->value());
  return c;
}

void ConnectionPane::setConfig(const SessionConfig& config) {
  setting_ = true;
  base_ = config;
  (config.connection == Connection::RobotOverTcp ? tcp_ : embedded_)->setChecked(true);
  int index = scenario_->findData(config.scenario);
  if (index < 0 && !config.scenario.isEmpty()) {
    scenario_->addItem(config.scenario, config.scenario);  // a path given on the command line
    index = scenario_->count() - 1;
  }
  scenario_->setCurrentIndex(index);
  showScenario(scenario_->currentData().toString());
  seed_->setValue(config.seed ? static_cast<int>(std::min<std::uint64_t>(*config.seed, kMaxSeed))
                              : kNoSeed);
  perception_->setCurrentIndex(perception_->findData(static_cast<int>(config.perception)));
  index = speed_->findData(config.speed);
  if (index < 0) {
    speed_->addItem(tr("×%1").arg(config.speed), config.speed);
    index = speed_->count() - 1;
  }
  speed_->setCurrentIndex(index);
  host_->setText(config.robot_host);
  port_->setValue(config.robot_port);
  setting_ = false;
}

}  // namespace handover::console
