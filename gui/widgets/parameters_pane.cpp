#include "gui/widgets/parameters_pane.h"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QHeaderView>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <cmath>
#include <numbers>

namespace handover::console {

namespace {

/// What a value without a measurement shows.
const QString kUnknown = QStringLiteral("—");

/// `v` with `decimals` places; a value that rounds to zero prints "0.0", not "-0.0".
QString fixed(double v, int decimals = 1) {
  const double scale = std::pow(10.0, decimals);
  double r = std::round(v * scale) / scale;
  if (r == 0.0)
    r = 0.0;  // drops the sign of −0
  return QString::number(r, 'f', decimals);
}

QString mm(double metres) {
  return fixed(metres * 1000.0);
}

template <typename Vector>
QString joined(const Vector& v, double scale, int decimals) {
  QStringList parts;
  for (int i = 0; i < v.size(); ++i)
    parts << fixed(v[i] * scale, decimals);
  return parts.join(QStringLiteral(", "));
}

template <typename Vector>
QString optionalJoined(const std::optional<Vector>& v, double scale, int decimals) {
  return v ? joined(*v, scale, decimals) : kUnknown;
}

QString orUnknown(const std::string& s) {
  return s.empty() ? kUnknown : QString::fromStdString(s);
}

}  // namespace

ParametersPane::ParametersPane(QWidget* parent) : QWidget(parent) {
  tree_ = new QTreeWidget(this);
  tree_->setColumnCount(2);
  tree_->setHeaderLabels({tr("Parameter"), tr("Value")});
  tree_->setRootIsDecorated(false);
  tree_->setUniformRowHeights(true);  // row heights never depend on the values
  tree_->setSelectionMode(QAbstractItemView::NoSelection);
  tree_->setFocusPolicy(Qt::NoFocus);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tree_);

  QTreeWidgetItem* g = addGroup(tr("Task"));
  addRow(g, QStringLiteral("task"), tr("Task"));
  addRow(g, QStringLiteral("phase"), tr("Phase"));
  addRow(g, QStringLiteral("stamp"), tr("Time (s)"));

  g = addGroup(tr("Vision"));
  addRow(g, QStringLiteral("vision_status"), tr("Vision status"));
  addRow(g, QStringLiteral("time_dif"), tr("time_dif (ms)"));
  addRow(g, QStringLiteral("target_seen"), tr("Target seen"));
  addRow(g, QStringLiteral("target_px"), tr("Target in image (px)"));
  addRow(g, QStringLiteral("target_camera"), tr("Target, camera (mm)"));
  addRow(g, QStringLiteral("target_world"), tr("Target, world (mm)"));
  addRow(g, QStringLiteral("hand_px"), tr("Hand in image (px)"));
  addRow(g, QStringLiteral("hand_world"), tr("Hand, world (mm)"));
  addRow(g, QStringLiteral("graspable"), tr("Graspable"));
  addRow(g, QStringLiteral("object_width"), tr("Object width (mm)"));

  g = addGroup(tr("Tracking"));
  addRow(g, QStringLiteral("zone"), tr("Step zone"));
  addRow(g, QStringLiteral("visual_error"), tr("Visual error x, y (mm)"));
  addRow(g, QStringLiteral("speed_scale"), tr("Speed scale"));

  g = addGroup(tr("Safety"));
  addRow(g, QStringLiteral("sf_body"), tr("SF_body"));
  addRow(g, QStringLiteral("sf_hand"), tr("SF_hand"));
  addRow(g, QStringLiteral("sf_force"), tr("SF_force"));
  addRow(g, QStringLiteral("trip"), tr("Trip"));
  addRow(g, QStringLiteral("trip_reason"), tr("Reason"));
  addRow(g, QStringLiteral("body_distance"), tr("Body distance (mm)"));
  addRow(g, QStringLiteral("force"), tr("Force / limit (N)"));
  addRow(g, QStringLiteral("forbid_close"), tr("Closing forbidden"));

  g = addGroup(tr("Robot"));
  addRow(g, QStringLiteral("tcp_pose"), tr("TCP (mm / deg)"));
  addRow(g, QStringLiteral("grip_width"), tr("Grip width (mm)"));
  addRow(g, QStringLiteral("grip_force"), tr("Grip force (N)"));

  tree_->expandAll();
  // Fixed columns: the label column as wide as its widest label, once; values stretch. A
  // changed value then repaints its row only, never relayouts the tree.
  const QFontMetrics metrics(tree_->font());
  int label_width = metrics.horizontalAdvance(tr("Parameter"));
  for (const QTreeWidgetItem* row : std::as_const(rows_))
    label_width = std::max(label_width, metrics.horizontalAdvance(row->text(0)));
  QHeaderView* header = tree_->header();
  header->setStretchLastSection(true);
  header->setSectionResizeMode(0, QHeaderView::Interactive);
  header->resizeSection(0, label_width + tree_->indentation() + 4 * metrics.averageCharWidth());
  clear();
}

QTreeWidgetItem* ParametersPane::addGroup(const QString& title) {
  auto* group = new QTreeWidgetItem(tree_, {title});
  QFont bold = group->font(0);
  bold.setBold(true);
  group->setFont(0, bold);
  group->setFirstColumnSpanned(true);
  return group;
}

void ParametersPane::addRow(QTreeWidgetItem* group, const QString& key, const QString& label) {
  auto* row = new QTreeWidgetItem(group, {label, kUnknown});
  rows_.insert(key, row);
  tones_.insert(key, Tone::Plain);
  keys_ << key;
}

void ParametersPane::setValue(const QString& key, const QString& text, Tone tone) {
  QTreeWidgetItem* row = rows_.value(key);
  if (row == nullptr)
    return;
  if (row->text(1) != text)
    row->setText(1, text);
  Tone& shown = tones_[key];
  if (shown == tone)
    return;
  shown = tone;
  switch (tone) {
    case Tone::Plain:
      row->setData(1, Qt::ForegroundRole, {});
      row->setData(1, Qt::BackgroundRole, {});
      break;
    case Tone::Good:
      row->setData(1, Qt::ForegroundRole, QColor(0x1b, 0x7a, 0x2e));
      row->setData(1, Qt::BackgroundRole, {});
      break;
    case Tone::Bad:
      row->setData(1, Qt::ForegroundRole, QColor(Qt::white));
      row->setData(1, Qt::BackgroundRole, QColor(0xc6, 0x28, 0x28));
      break;
  }
}

void ParametersPane::setParameters(const ParameterSnapshot& p) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  setValue(QStringLiteral("task"), orUnknown(p.task));
  setValue(QStringLiteral("phase"), p.phase.empty()
                                        ? orUnknown(p.phase)
                                        : QCoreApplication::translate("Phase", p.phase.c_str()));
  setValue(QStringLiteral("stamp"), fixed(p.stamp_s, 3));

  setValue(QStringLiteral("vision_status"), orUnknown(p.vision_status));
  setValue(QStringLiteral("time_dif"), fixed(p.time_dif_s * 1000.0));
  setValue(QStringLiteral("target_seen"), p.target_seen ? tr("yes") : tr("no"),
           p.target_seen ? Tone::Good : Tone::Plain);
  setValue(QStringLiteral("target_px"), optionalJoined(p.target_px, 1.0, 0));
  setValue(QStringLiteral("target_camera"), optionalJoined(p.p_camera_target_m, 1000.0, 1));
  setValue(QStringLiteral("target_world"), optionalJoined(p.p_world_target_m, 1000.0, 1));
  setValue(QStringLiteral("hand_px"), optionalJoined(p.hand_px, 1.0, 0));
  setValue(QStringLiteral("hand_world"), optionalJoined(p.p_world_hand_m, 1000.0, 1));
  // 000 Eq. 4: the object's width against the gripper's opening.
  setValue(QStringLiteral("graspable"),
           !p.graspable ? tr("unknown") : (*p.graspable ? tr("yes") : tr("no")),
           !p.graspable ? Tone::Plain : (*p.graspable ? Tone::Good : Tone::Bad));
  setValue(QStringLiteral("object_width"), p.object_width_m ? mm(*p.object_width_m) : kUnknown);

  // 000 Fig. 9: zone 0 is "arrived"; −1 means no target to track.
  const bool tracking = p.zone >= 0;
  setValue(QStringLiteral("zone"), tracking ? QString::number(p.zone) : kUnknown,
           tracking && p.zone == 0 ? Tone::Good : Tone::Plain);
  setValue(QStringLiteral("visual_error"),
           tracking ? joined(p.visual_error_m, 1000.0, 1) : kUnknown);
  setValue(QStringLiteral("speed_scale"), fixed(p.speed_scale, 2));

  // 000 §3D: 1 = tripped.
  const auto flag = [this](const QString& key, bool tripped) {
    setValue(key, tripped ? QStringLiteral("1") : QStringLiteral("0"),
             tripped ? Tone::Bad : Tone::Good);
  };
  flag(QStringLiteral("sf_body"), p.sf_body);
  flag(QStringLiteral("sf_hand"), p.sf_hand);
  flag(QStringLiteral("sf_force"), p.sf_force);
  setValue(QStringLiteral("trip"), orUnknown(p.trip), p.trip.empty() ? Tone::Plain : Tone::Bad);
  setValue(QStringLiteral("trip_reason"), orUnknown(p.verdict_reason));
  // 0 means no body point seen (session_types.h).
  setValue(QStringLiteral("body_distance"),
           p.body_distance_m > 0.0 ? mm(p.body_distance_m) : kUnknown);
  const bool over = p.force_limit_n > 0.0 && p.force_n > p.force_limit_n;
  setValue(QStringLiteral("force"),
           tr("%1 / %2").arg(fixed(p.force_n),
                             p.force_limit_n > 0.0 ? fixed(p.force_limit_n) : kUnknown),
           over ? Tone::Bad : Tone::Plain);
  setValue(QStringLiteral("forbid_close"), p.forbid_close ? tr("yes") : tr("no"));

  setValue(QStringLiteral("tcp_pose"), tr("%1 / %2").arg(joined(p.p_world_tcp_m, 1000.0, 1),
                                                         joined(p.rpy_world_tcp_rad, kDeg, 1)));
  setValue(QStringLiteral("grip_width"), mm(p.gripper_width_m));
  setValue(QStringLiteral("grip_force"), fixed(p.gripper_force_n));
}

void ParametersPane::clear() {
  for (const QString& key : std::as_const(keys_))
    setValue(key, kUnknown);
}

QString ParametersPane::valueText(const QString& key) const {
  const QTreeWidgetItem* row = rows_.value(key);
  return row != nullptr ? row->text(1) : QString();
}

QStringList ParametersPane::keys() const {
  return keys_;
}

}  // namespace handover::console
