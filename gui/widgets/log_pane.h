#pragma once
// The event log: every engine event (phase changes, status, errors, safety trips,
// announcements) and the console's own messages, with time and severity, filterable by
// severity and text. Bounded: the oldest rows go in chunks, so a long session costs a fixed
// amount of memory and one removal per chunk, not one per event.

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>
#include <QString>
#include <QWidget>
#include <deque>
#include <vector>

#include "gui/session/session_types.h"

class QComboBox;
class QLineEdit;
class QTableView;

namespace handover::console {

enum class LogSeverity { Info = 0, Warning = 1, Error = 2 };

/// Info / warning / error of an engine event: errors and safety trips are errors, a retry is a
/// warning, the rest (phase changes, status, announcements) is information.
LogSeverity severityOf(const task::EngineEvent& event);

/// The rows, oldest first.
class LogModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { Time, Severity, Phase, Text, ColumnCount };
  /// Sort/filter key of the severity column (an int of LogSeverity).
  static constexpr int kSeverityRole = Qt::UserRole + 1;

  struct Entry {
    double stamp_s = 0.0;
    LogSeverity severity = LogSeverity::Info;
    QString phase;
    QString text;
  };

  explicit LogModel(int capacity, QObject* parent = nullptr);

  /// Appends in order with one insertion; drops the oldest rows first when over capacity.
  void append(std::vector<Entry> entries);
  void clear();
  int capacity() const { return capacity_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  static QString severityName(LogSeverity severity);

 private:
  std::deque<Entry> rows_;
  int capacity_;
  int chunk_;
};

/// Severity at least a minimum, and a text (case-insensitive) in the phase or the text.
class LogFilter : public QSortFilterProxyModel {
  Q_OBJECT

 public:
  using QSortFilterProxyModel::QSortFilterProxyModel;
  void setMinimumSeverity(LogSeverity severity);
  void setText(const QString& text);

 protected:
  bool filterAcceptsRow(int source_row, const QModelIndex& source_parent) const override;

 private:
  LogSeverity minimum_ = LogSeverity::Info;
  QString text_;
};

class LogPane : public QWidget {
  Q_OBJECT

 public:
  using Severity = LogSeverity;
  /// `capacity`: the newest rows kept (the oldest go in chunks of a tenth of it).
  explicit LogPane(QWidget* parent = nullptr, int capacity = 20000);

  void appendEvent(const ConsoleEvent& event);
  /// The console's own messages (an operator's mistake: "unknown object 'xyz'"), under the
  /// phase of the newest event.
  void appendMessage(Severity severity, double stamp_s, const QString& text);
  /// One insertion for the whole batch, in order.
  void appendEvents(const std::vector<ConsoleEvent>& events);
  void clear();

  // For tests.
  int rowCount() const;  ///< Unfiltered.
  int visibleRowCount() const;
  QString visibleText(int row, int column) const;
  /// Whether the view follows the newest row (the user has not scrolled up).
  bool followsNewest() const { return follow_; }
  QComboBox* severityFilter() const { return severity_; }
  QLineEdit* textFilter() const { return text_; }
  QTableView* view() const { return view_; }

 private:
  LogModel::Entry entryOf(const task::EngineEvent& event);

  LogModel* model_ = nullptr;
  LogFilter* filter_ = nullptr;
  QTableView* view_ = nullptr;
  QComboBox* severity_ = nullptr;
  QLineEdit* text_ = nullptr;
  QString phase_;  ///< The newest event's phase, for the console's own messages.
  bool follow_ = true;
};

}  // namespace handover::console
