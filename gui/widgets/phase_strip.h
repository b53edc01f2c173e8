#pragma once
// The phase strip: both flows of 000 Fig. 3 as rows of phases (to the human, from the human)
// plus the safe-end phases, the current one highlighted and the ones done ticked; below it the
// history of this episode with each phase's duration (retries show as a phase entered again),
// and the newest announcement as a banner the operator reads at a glance.

#include <QString>
#include <QStringList>
#include <QWidget>
#include <optional>
#include <string>
#include <vector>

class QLabel;
class QTreeWidget;

namespace handover::console {

class PhaseStrip : public QWidget {
  Q_OBJECT

 public:
  enum class Flow { ToHuman, FromHuman, SafeEnd };
  enum class ChipState { Pending, Current, Done, Failed };

  explicit PhaseStrip(QWidget* parent = nullptr);

  /// "to-human" / "from-human": the flow whose row is emphasised (another text: none).
  void setTaskKind(const std::string& kind);
  /// The engine entered `phase` at `stamp_s` (engine clock); the previous phase ends there.
  void phaseChanged(const std::string& phase, double stamp_s);
  /// The episode ended: the running phase ends at `stamp_s`.
  void finish(double stamp_s, bool success, const QString& detail);
  /// The newest announcement, already translated; urgent ones (safety) in red.
  void setAnnouncement(const QString& translated_text, bool urgent = false);
  /// A new episode: no history, no current phase, no banner.
  void reset();

  // For tests.
  QStringList history() const;  ///< Phase names in the order entered.
  /// Each history entry's duration; empty for the phase still running.
  std::vector<std::optional<double>> durations() const;
  QString currentPhase() const;
  QString bannerText() const;
  bool bannerUrgent() const;
  QString outcomeText() const;
  QStringList phases(Flow flow) const;
  ChipState chipState(Flow flow, const QString& phase) const;
  /// Where that phase's chip is, in this widget's coordinates (empty if there is none).
  QRect chipRect(Flow flow, const QString& phase) const;
  std::optional<Flow> activeFlow() const { return active_; }

 private:
  struct Chip {
    QString name;
    QLabel* label = nullptr;
    ChipState state = ChipState::Pending;
    bool emphasised = false;  ///< Its row is the active flow's (or safe end while in it).
  };
  struct Row {
    Flow flow = Flow::ToHuman;
    QLabel* title = nullptr;
    std::vector<Chip> chips;
    int title_emphasised = -1;  ///< As last styled; −1 before the first time.
  };
  struct Entry {
    std::string phase;
    double start_s = 0.0;
    std::optional<double> duration_s;
    bool retry = false;
  };

  int indexIn(const Row& row, const std::string& phase) const;
  const Chip* findChip(Flow flow, const QString& phase) const;
  void closeRunning(double stamp_s);
  void restyle();
  static void styleChip(Chip& chip, ChipState state, bool emphasised);

  std::vector<Row> rows_;
  std::optional<Flow> active_;
  std::vector<Entry> entries_;
  bool finished_ = false, success_ = false;
  QLabel* banner_ = nullptr;
  bool banner_urgent_ = false;
  QLabel* outcome_ = nullptr;
  QTreeWidget* history_ = nullptr;
};

}  // namespace handover::console
