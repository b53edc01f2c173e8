#include "gui/widgets/log_pane.h"

#include <QBrush>
#include <QColor>
#include <QComboBox>
#include <QCoreApplication>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QScrollBar>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

namespace handover::console {

LogSeverity severityOf(const task::EngineEvent& event) {
  using Kind = task::EngineEvent::Kind;
  switch (event.kind) {
    case Kind::Error:
    case Kind::SafetyTrip:
      return LogSeverity::Error;
    case Kind::Status:
      // The engine's retry ("retry from track-object: …") is the one status worth a look.
      return event.text.starts_with("retry") ? LogSeverity::Warning : LogSeverity::Info;
    case Kind::PhaseChanged:
    case Kind::Announcement:
      return LogSeverity::Info;
  }
  return LogSeverity::Info;
}

// ---------------------------------------------------------------------------------------------

LogModel::LogModel(int capacity, QObject* parent)
    : QAbstractTableModel(parent),
      capacity_(std::max(1, capacity)),
      chunk_(std::max(1, capacity_ / 10)) {}

void LogModel::append(std::vector<Entry> entries) {
  if (entries.empty())
    return;
  // More than fit: only the newest of the batch could stay anyway.
  if (entries.size() > static_cast<std::size_t>(capacity_))
    entries.erase(entries.begin(), entries.end() - capacity_);
  const int size = static_cast<int>(rows_.size());
  const int incoming = static_cast<int>(entries.size());
  if (size + incoming > capacity_) {
    // Whole chunks: a full log then drops once per chunk, not once per event.
    const int drop = std::min(size, std::max(chunk_, size + incoming - capacity_));
    beginRemoveRows({}, 0, drop - 1);
    rows_.erase(rows_.begin(), rows_.begin() + drop);
    endRemoveRows();
  }
  const int first = static_cast<int>(rows_.size());
  beginInsertRows({}, first, first + incoming - 1);
  std::move(entries.begin(), entries.end(), std::back_inserter(rows_));
  endInsertRows();
}

void LogModel::clear() {
  beginResetModel();
  rows_.clear();
  endResetModel();
}

int LogModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int LogModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QString LogModel::severityName(LogSeverity severity) {
  switch (severity) {
    case LogSeverity::Info:
      return tr("info");
    case LogSeverity::Warning:
      return tr("warning");
    case LogSeverity::Error:
      return tr("error");
  }
  return {};
}

QVariant LogModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(rows_.size()))
    return {};
  const Entry& e = rows_[static_cast<std::size_t>(index.row())];
  if (role == kSeverityRole)
    return static_cast<int>(e.severity);
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case Time:
        return QString::number(e.stamp_s, 'f', 3);
      case Severity:
        return severityName(e.severity);
      case Phase:
        return e.phase;
      case Text:
        return e.text;
      default:
        return {};
    }
  }
  if (role == Qt::ForegroundRole && e.severity != LogSeverity::Info)
    return QBrush(e.severity == LogSeverity::Error ? QColor(0xc6, 0x28, 0x28)
                                                   : QColor(0xb2, 0x6a, 0x00));
  if (role == Qt::TextAlignmentRole && index.column() == Time)
    return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
  return {};
}

QVariant LogModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
    return {};
  switch (section) {
    case Time:
      return tr("Time (s)");
    case Severity:
      return tr("Severity");
    case Phase:
      return tr("Phase");
    case Text:
      return tr("Event");
    default:
      return {};
  }
}

// ---------------------------------------------------------------------------------------------

void LogFilter::setMinimumSeverity(LogSeverity severity) {
  if (severity == minimum_)
    return;
  minimum_ = severity;
  invalidateRowsFilter();
}

void LogFilter::setText(const QString& text) {
  if (text == text_)
    return;
  text_ = text;
  invalidateRowsFilter();
}

bool LogFilter::filterAcceptsRow(int source_row, const QModelIndex& source_parent) const {
  const QAbstractItemModel* source = sourceModel();
  const QModelIndex severity = source->index(source_row, LogModel::Severity, source_parent);
  if (severity.data(LogModel::kSeverityRole).toInt() < static_cast<int>(minimum_))
    return false;
  if (text_.isEmpty())
    return true;
  for (const int column : {LogModel::Phase, LogModel::Text})
    if (source->index(source_row, column, source_parent)
            .data()
            .toString()
            .contains(text_, Qt::CaseInsensitive))
      return true;
  return false;
}

// ---------------------------------------------------------------------------------------------

LogPane::LogPane(QWidget* parent, int capacity) : QWidget(parent) {
  model_ = new LogModel(capacity, this);
  filter_ = new LogFilter(this);
  filter_->setSourceModel(model_);

  severity_ = new QComboBox(this);
  severity_->addItem(tr("All"), static_cast<int>(LogSeverity::Info));
  severity_->addItem(tr("Warnings and errors"), static_cast<int>(LogSeverity::Warning));
  severity_->addItem(tr("Errors only"), static_cast<int>(LogSeverity::Error));
  text_ = new QLineEdit(this);
  text_->setPlaceholderText(tr("Filter"));
  text_->setClearButtonEnabled(true);
  auto* filters = new QHBoxLayout;
  filters->addWidget(severity_);
  filters->addWidget(text_, 1);

  view_ = new QTableView(this);
  view_->setModel(filter_);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setWordWrap(false);
  view_->setShowGrid(false);
  view_->setAlternatingRowColors(true);
  view_->setSortingEnabled(false);  // oldest first, always: sorting would reorder each batch
  view_->verticalHeader()->hide();
  // Fixed row heights and column widths: appending never measures rows.
  view_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 4);
  const QFontMetrics metrics(view_->font());
  QHeaderView* header = view_->horizontalHeader();
  header->setSectionResizeMode(QHeaderView::Interactive);
  header->setStretchLastSection(true);
  header->resizeSection(LogModel::Time, metrics.horizontalAdvance(QStringLiteral("000000.0000")));
  int severity_width = metrics.horizontalAdvance(tr("Severity"));
  for (const LogSeverity s : {LogSeverity::Info, LogSeverity::Warning, LogSeverity::Error})
    severity_width = std::max(severity_width, metrics.horizontalAdvance(LogModel::severityName(s)));
  header->resizeSection(LogModel::Severity, severity_width + 2 * metrics.averageCharWidth());
  header->resizeSection(LogModel::Phase,
                        metrics.horizontalAdvance(QStringLiteral("approach-object00")));

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(filters);
  layout->addWidget(view_, 1);

  connect(severity_, &QComboBox::currentIndexChanged, this, [this](int index) {
    filter_->setMinimumSeverity(static_cast<LogSeverity>(severity_->itemData(index).toInt()));
  });
  connect(text_, &QLineEdit::textChanged, filter_, &LogFilter::setText);

  // Follow the newest row unless the user scrolled away from the bottom: the range grows when
  // rows come in, and only a follower is moved along with it.
  QScrollBar* bar = view_->verticalScrollBar();
  connect(bar, &QScrollBar::valueChanged, this,
          [this, bar](int value) { follow_ = value >= bar->maximum(); });
  connect(bar, &QScrollBar::rangeChanged, this, [this, bar](int, int maximum) {
    if (follow_)
      bar->setValue(maximum);
  });
}

LogModel::Entry LogPane::entryOf(const task::EngineEvent& event) {
  using Kind = task::EngineEvent::Kind;
  LogModel::Entry entry;
  entry.stamp_s = event.stamp_s;
  entry.severity = severityOf(event);
  entry.phase = QString::fromStdString(event.phase);
  const QString text = QString::fromStdString(event.text);
  switch (event.kind) {
    case Kind::PhaseChanged:
      entry.text = tr("entered %1").arg(text);
      // A phase change names its phase in the text (engine.cpp's enterPhase).
      if (entry.phase.isEmpty())
        entry.phase = text;
      break;
    case Kind::Announcement:
      // An untranslated source string (engine_events.h): shown as the voice says it.
      entry.text =
          tr("says: %1").arg(QCoreApplication::translate("Announcement", event.text.c_str()));
      break;
    case Kind::SafetyTrip:
      entry.text = tr("safety: %1").arg(text);
      break;
    case Kind::Status:
    case Kind::Error:
      entry.text = text;
      break;
  }
  if (!entry.phase.isEmpty())
    phase_ = entry.phase;
  return entry;
}

void LogPane::appendEvent(const ConsoleEvent& event) {
  std::vector<LogModel::Entry> entries;
  entries.push_back(entryOf(event.event));
  model_->append(std::move(entries));
}

void LogPane::appendEvents(const std::vector<ConsoleEvent>& events) {
  std::vector<LogModel::Entry> entries;
  entries.reserve(events.size());
  for (const ConsoleEvent& event : events)
    entries.push_back(entryOf(event.event));
  model_->append(std::move(entries));
}

void LogPane::appendMessage(Severity severity, double stamp_s, const QString& text) {
  LogModel::Entry entry;
  entry.stamp_s = stamp_s;
  entry.severity = severity;
  entry.phase = phase_;
  entry.text = text;
  std::vector<LogModel::Entry> entries;
  entries.push_back(std::move(entry));
  model_->append(std::move(entries));
}

void LogPane::clear() {
  model_->clear();
  phase_.clear();
  follow_ = true;
}

int LogPane::rowCount() const {
  return model_->rowCount();
}

int LogPane::visibleRowCount() const {
  return filter_->rowCount();
}

QString LogPane::visibleText(int row, int column) const {
  return filter_->index(row, column).data().toString();
}

}  // namespace handover::console
