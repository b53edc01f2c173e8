#pragma once
// The parameter panel (000 §3A's vision control panel): the newest cycle's numbers — where the
// target and the hand are, what vision says, the step zone (000 Fig. 9), the safety features
// SF_body / SF_hand / SF_force (000 §3D: 1 = tripped), and the robot's pose and gripper.
// SI inside, mm / deg / ms in the labels only.

#include <QHash>
#include <QString>
#include <QWidget>

#include "gui/session/session_types.h"

class QTreeWidget;
class QTreeWidgetItem;

namespace handover::console {

class ParametersPane : public QWidget {
  Q_OBJECT

 public:
  explicit ParametersPane(QWidget* parent = nullptr);

  /// Shows `parameters`; only rows whose text changed are touched (no relayout: the tree's
  /// columns have fixed widths).
  void setParameters(const ParameterSnapshot& parameters);
  /// Every value back to "—" (no episode).
  void clear();

  /// The value shown for `key` ("target_world", "vision_status", "zone", "sf_body",
  /// "tcp_pose", "grip_width", …); an empty string for an unknown key. For tests.
  QString valueText(const QString& key) const;
  /// Every key, in display order. For tests.
  QStringList keys() const;

 private:
  enum class Tone { Plain, Good, Bad };
  QTreeWidgetItem* addGroup(const QString& title);
  void addRow(QTreeWidgetItem* group, const QString& key, const QString& label);
  void setValue(const QString& key, const QString& text, Tone tone = Tone::Plain);

  QTreeWidget* tree_ = nullptr;
  QHash<QString, QTreeWidgetItem*> rows_;
  QHash<QString, Tone> tones_;
  QStringList keys_;
};

}  // namespace handover::console
