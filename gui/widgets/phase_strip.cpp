#include "gui/widgets/phase_strip.h"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "engine/task/phases.h"

namespace handover::console {

namespace {

QStringList namesOf(const task::PhaseList& phases) {
  QStringList names;
  for (const auto& phase : phases)
    names << QString::fromUtf8(phase->name());
  return names;
}

/// A phase's name for the operator. The engine's names are identifiers; translations may map
/// them (context "Phase"), and without one the identifier itself shows.
QString displayName(const QString& phase) {
  return QCoreApplication::translate("Phase", phase.toUtf8().constData());
}

QString seconds(double s) {
  return QString::number(std::max(0.0, s), 'f', 2);
}

}  // namespace

PhaseStrip::PhaseStrip(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);

  // The banner: what the robot last said, large; its height is fixed at two lines so a new
  // announcement never moves the rest of the pane.
  banner_ = new QLabel(this);
  QFont banner_font = banner_->font();
  banner_font.setPointSizeF(banner_font.pointSizeF() * 1.6);
  banner_font.setBold(true);
  banner_->setFont(banner_font);
  banner_->setWordWrap(true);
  banner_->setAlignment(Qt::AlignCenter);
  banner_->setFixedHeight(QFontMetrics(banner_font).lineSpacing() * 2 + 16);
  banner_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  layout->addWidget(banner_);
  setAnnouncement({}, false);

  // The flows of 000 Fig. 3, straight from the engine so the strip cannot drift from it.
  auto* chips = new QWidget;
  auto* rows = new QVBoxLayout(chips);
  rows->setContentsMargins(2, 2, 2, 2);
  rows->setSpacing(3);
  const std::pair<Flow, QString> flows[] = {
      {Flow::ToHuman, tr("To the human")},
      {Flow::FromHuman, tr("From the human")},
      {Flow::SafeEnd, tr("Safe end")},
  };
  // The row titles share one width, that of the widest in bold (the active row's is bold).
  QFont bold_title = font();
  bold_title.setBold(true);
  int title_width = 0;
  for (const auto& flow : flows)
    title_width = std::max(title_width, QFontMetrics(bold_title).horizontalAdvance(flow.second));
  for (const auto& [flow, title] : flows) {
    const QStringList names = namesOf(flow == Flow::ToHuman     ? task::toHumanPhases()
                                      : flow == Flow::FromHuman ? task::fromHumanPhases()
                                                                : task::safeEndPhases());
    auto* line = new QHBoxLayout;
    line->setSpacing(4);
    Row row;
    row.flow = flow;
    row.title = new QLabel(title, chips);
    row.title->setFixedWidth(title_width + 8);
    line->addWidget(row.title);
    for (const QString& name : names) {
      Chip chip;
      chip.name = name;
      chip.label = new QLabel(displayName(name), chips);
      chip.label->setAlignment(Qt::AlignCenter);
      // Wide enough for the tick and bold text: a state change never resizes a chip.
      QFont bold = chip.label->font();
      bold.setBold(true);
      chip.label->setMinimumWidth(
          QFontMetrics(bold).horizontalAdvance(QStringLiteral("✓ ") + displayName(name)) + 12);
      line->addWidget(chip.label);
      row.chips.push_back(chip);
    }
    line->addStretch(1);
    rows->addLayout(line);
    rows_.push_back(std::move(row));
  }
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(chips);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  scroll->setFixedHeight(chips->sizeHint().height() +
                         scroll->horizontalScrollBar()->sizeHint().height());
  layout->addWidget(scroll);

  outcome_ = new QLabel(this);
  layout->addWidget(outcome_);

  history_ = new QTreeWidget(this);
  history_->setColumnCount(5);
  history_->setHeaderLabels(
      {tr("#"), tr("Phase"), tr("Start (s)"), tr("Duration (s)"), tr("Note")});
  history_->setRootIsDecorated(false);
  history_->setUniformRowHeights(true);
  history_->setSelectionMode(QAbstractItemView::NoSelection);
  const QFontMetrics metrics(history_->font());
  history_->header()->resizeSection(0, metrics.horizontalAdvance(QStringLiteral("0000")));
  history_->header()->resizeSection(
      1, metrics.horizontalAdvance(QStringLiteral("approach-object0000")));
  history_->header()->resizeSection(2, metrics.horizontalAdvance(QStringLiteral("00000.00000")));
  history_->header()->resizeSection(3, metrics.horizontalAdvance(QStringLiteral("00000.00000")));
  history_->header()->setStretchLastSection(true);
  // A few rows (it scrolls to the newest): the camera panes below need the height.
  history_->setMaximumHeight(metrics.height() * 8);
  layout->addWidget(history_, 1);

  restyle();
}

void PhaseStrip::setTaskKind(const std::string& kind) {
  if (kind == "to-human")
    active_ = Flow::ToHuman;
  else if (kind == "from-human")
    active_ = Flow::FromHuman;
  else
    active_.reset();
  restyle();
}

void PhaseStrip::closeRunning(double stamp_s) {
  if (entries_.empty() || entries_.back().duration_s)
    return;
  Entry& last = entries_.back();
  last.duration_s = stamp_s - last.start_s;
  history_->topLevelItem(history_->topLevelItemCount() - 1)->setText(3, seconds(*last.duration_s));
}

void PhaseStrip::phaseChanged(const std::string& phase, double stamp_s) {
  closeRunning(stamp_s);
  finished_ = false;
  // A phase entered again is the engine's retry (it went back to track again).
  const bool retry = std::any_of(entries_.begin(), entries_.end(),
                                 [&](const Entry& e) { return e.phase == phase; });
  entries_.push_back({phase, stamp_s, std::nullopt, retry});
  const QString name = QString::fromStdString(phase);
  auto* item = new QTreeWidgetItem(
      history_, {QString::number(entries_.size()), displayName(name),
                 QString::number(stamp_s, 'f', 2), tr("running"), retry ? tr("retry") : QString()});
  if (retry)
    item->setForeground(4, QColor(0xb2, 0x6a, 0x00));
  history_->scrollToItem(item);
  // Without a task kind, a phase only one flow has tells which flow runs.
  if (!active_) {
    const Row* only = nullptr;
    int count = 0;
    for (const Row& row : rows_)
      if (row.flow != Flow::SafeEnd && indexIn(row, phase) >= 0) {
        only = &row;
        ++count;
      }
    if (count == 1)
      active_ = only->flow;
  }
  restyle();
}

void PhaseStrip::finish(double stamp_s, bool success, const QString& detail) {
  closeRunning(stamp_s);
  finished_ = true;
  success_ = success;
  const double total = entries_.empty() ? 0.0 : stamp_s - entries_.front().start_s;
  if (success)
    outcome_->setText(tr("Succeeded after %1 s").arg(seconds(total)));
  else if (detail.isEmpty())
    outcome_->setText(tr("Failed after %1 s").arg(seconds(total)));
  else
    outcome_->setText(tr("Failed after %1 s: %2").arg(seconds(total), detail));
  outcome_->setStyleSheet(success
                              ? QStringLiteral("QLabel { color: #1b5e20; font-weight: bold; }")
                              : QStringLiteral("QLabel { color: #c62828; font-weight: bold; }"));
  restyle();
}

void PhaseStrip::setAnnouncement(const QString& translated_text, bool urgent) {
  if (banner_->text() != translated_text)
    banner_->setText(translated_text);
  if (urgent == banner_urgent_ && !banner_->styleSheet().isEmpty())
    return;
  banner_urgent_ = urgent;
  banner_->setStyleSheet(
      urgent
          ? QStringLiteral("QLabel { background: #c62828; color: white; border-radius: 4px; }")
          : QStringLiteral("QLabel { background: #fff4c2; color: #202020; border-radius: 4px; }"));
}

void PhaseStrip::reset() {
  entries_.clear();
  history_->clear();
  finished_ = false;
  success_ = false;
  outcome_->clear();
  outcome_->setStyleSheet({});
  setAnnouncement({}, false);
  restyle();
}

int PhaseStrip::indexIn(const Row& row, const std::string& phase) const {
  const QString name = QString::fromStdString(phase);
  for (std::size_t i = 0; i < row.chips.size(); ++i)
    if (row.chips[i].name == name)
      return static_cast<int>(i);
  return -1;
}

void PhaseStrip::restyle() {
  for (Row& row : rows_) {
    // A flow's row counts only when it is the active flow; the safe end's once it was entered.
    const bool considered = row.flow == Flow::SafeEnd || (active_ && row.flow == *active_);
    int reached = -1;
    bool is_latest = false;
    if (considered)
      for (auto e = entries_.rbegin(); e != entries_.rend(); ++e) {
        reached = indexIn(row, e->phase);
        if (reached >= 0) {
          is_latest = e == entries_.rbegin();
          break;
        }
      }
    const bool emphasised = row.flow == Flow::SafeEnd ? reached >= 0 : considered;
    // Where the row stopped: still running there, left for good (done, or the flow phase that
    // failed and sent the episode to its safe end), or not reached.
    ChipState at_reached = ChipState::Current;
    if (!is_latest || finished_) {
      if (row.flow == Flow::SafeEnd)
        at_reached = finished_ ? ChipState::Done : ChipState::Failed;
      else
        at_reached = is_latest && success_ ? ChipState::Done : ChipState::Failed;
    }
    for (std::size_t i = 0; i < row.chips.size(); ++i) {
      const int index = static_cast<int>(i);
      const ChipState state = index < reached    ? ChipState::Done
                              : index == reached ? at_reached
                                                 : ChipState::Pending;
      styleChip(row.chips[i], state, emphasised);
    }
    if (row.title_emphasised != static_cast<int>(emphasised)) {
      row.title_emphasised = static_cast<int>(emphasised);
      QFont title_font = row.title->font();
      title_font.setBold(emphasised);
      row.title->setFont(title_font);
      row.title->setStyleSheet(emphasised ? QString()
                                          : QStringLiteral("QLabel { color: #9a9a9a; }"));
    }
  }
}

void PhaseStrip::styleChip(Chip& chip, ChipState state, bool emphasised) {
  if (chip.label->styleSheet().size() > 0 && chip.state == state && chip.emphasised == emphasised)
    return;
  chip.state = state;
  chip.emphasised = emphasised;
  const QString name = displayName(chip.name);
  QString style;
  QString text = name;
  switch (state) {
    case ChipState::Pending:
      style =
          emphasised
              ? QStringLiteral("color: #303030; background: #eeeeee; border: 1px solid #c4c4c4;")
              : QStringLiteral(
                    "color: #a8a8a8; background: transparent; border: 1px solid #e4e4e4;");
      break;
    case ChipState::Current:
      style = QStringLiteral(
          "color: white; background: #1e63c8; border: 1px solid #0d3c85; font-weight: bold;");
      break;
    case ChipState::Done:
      style = QStringLiteral("color: #1b5e20; background: #d7ecd9; border: 1px solid #a5d6a7;");
      text = tr("✓ %1").arg(name);
      break;
    case ChipState::Failed:
      style = QStringLiteral(
          "color: white; background: #c62828; border: 1px solid #8e1c1c; font-weight: bold;");
      text = tr("✗ %1").arg(name);
      break;
  }
  chip.label->setText(text);
  chip.label->setStyleSheet(
      QStringLiteral("QLabel { %1 border-radius: 3px; padding: 2px 4px; }").arg(style));
}

QStringList PhaseStrip::history() const {
  QStringList names;
  for (const Entry& e : entries_)
    names << QString::fromStdString(e.phase);
  return names;
}

std::vector<std::optional<double>> PhaseStrip::durations() const {
  std::vector<std::optional<double>> out;
  for (const Entry& e : entries_)
    out.push_back(e.duration_s);
  return out;
}

QString PhaseStrip::currentPhase() const {
  if (finished_ || entries_.empty())
    return {};
  return QString::fromStdString(entries_.back().phase);
}

QString PhaseStrip::bannerText() const {
  return banner_->text();
}

bool PhaseStrip::bannerUrgent() const {
  return banner_urgent_;
}

QString PhaseStrip::outcomeText() const {
  return outcome_->text();
}

QStringList PhaseStrip::phases(Flow flow) const {
  QStringList names;
  for (const Row& row : rows_)
    if (row.flow == flow)
      for (const Chip& chip : row.chips)
        names << chip.name;
  return names;
}

const PhaseStrip::Chip* PhaseStrip::findChip(Flow flow, const QString& phase) const {
  for (const Row& row : rows_)
    if (row.flow == flow)
      for (const Chip& chip : row.chips)
        if (chip.name == phase)
          return &chip;
  return nullptr;
}

PhaseStrip::ChipState PhaseStrip::chipState(Flow flow, const QString& phase) const {
  const Chip* chip = findChip(flow, phase);
  return chip != nullptr ? chip->state : ChipState::Pending;
}

QRect PhaseStrip::chipRect(Flow flow, const QString& phase) const {
  const Chip* chip = findChip(flow, phase);
  if (chip == nullptr)
    return {};
  return QRect(chip->label->mapTo(this, QPoint(0, 0)), chip->label->size());
}

}  // namespace handover::console
