#include "gui/widgets/task_panel.h"

#include <QAction>
#include <QButtonGroup>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QImage>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QRadioButton>
#include <QStyle>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "engine/resources.h"
#include "engine/task/engine_settings.h"

namespace handover::console {
namespace {

const QString kToHuman = QStringLiteral("to-human");
const QString kFromHuman = QStringLiteral("from-human");

int mm(double m) {
  return static_cast<int>(std::lround(m * 1000.0));
}

bool allDigits(const QString& text) {
  return !text.isEmpty() &&
         std::all_of(text.begin(), text.end(), [](QChar c) { return c.isDigit(); });
}

QTableWidgetItem* readOnlyItem(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
  return item;
}

void setupTable(QTableWidget* table, const QStringList& headers) {
  table->setColumnCount(static_cast<int>(headers.size()));
  table->setHorizontalHeaderLabels(headers);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->setSelectionMode(QAbstractItemView::SingleSelection);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->verticalHeader()->setVisible(false);
  table->horizontalHeader()->setStretchLastSection(true);
  table->setAlternatingRowColors(true);
}

int selectedRow(const QTableWidget* table) {
  const QModelIndexList rows = table->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

void selectRow(QTableWidget* table, int row) {
  table->setCurrentCell(row, 0, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  table->scrollToItem(table->item(row, 0));
}

}  // namespace

TaskPanel::TaskPanel(const task::Workcell& cell, QWidget* parent)
    : TaskPanel(cell,
                QDir(QString::fromStdString((resourceDir() / "object_db" / "images").string())),
                parent) {}

TaskPanel::TaskPanel(const task::Workcell& cell, const QDir& images_dir, QWidget* parent)
    : QWidget(parent), cell_(cell), open_width_m_(task::EngineSettings{}.open_width_m) {
  auto* layout = new QVBoxLayout(this);

  // The task.
  auto* task_box = new QGroupBox(tr("Task"), this);
  auto* task_layout = new QHBoxLayout(task_box);
  to_human_ = new QRadioButton(tr("To the human (bring an object)"), task_box);
  from_human_ = new QRadioButton(tr("From the human (take it, put it down)"), task_box);
  from_human_->setChecked(true);
  auto* task_group = new QButtonGroup(this);
  task_group->addButton(to_human_);
  task_group->addButton(from_human_);
  task_layout->addWidget(to_human_);
  task_layout->addWidget(from_human_);
  layout->addWidget(task_box);

  // The object database.
  auto* object_box = new QGroupBox(tr("Object"), this);
  auto* object_layout = new QVBoxLayout(object_box);
  auto* filter_row = new QHBoxLayout;
  filter_ = new QLineEdit(object_box);
  filter_->setPlaceholderText(tr("Search by ID or name"));
  filter_->setClearButtonEnabled(true);
  auto* object_default = new QPushButton(tr("Scenario's object"), object_box);
  object_default->setToolTip(tr("Use the object the scenario names"));
  filter_row->addWidget(filter_, 1);
  filter_row->addWidget(object_default);
  object_layout->addLayout(filter_row);
  filter_message_ = new QLabel(object_box);
  filter_message_->setStyleSheet(QStringLiteral("color: #b00020;"));
  filter_message_->setVisible(false);
  object_layout->addWidget(filter_message_);
  objects_ = new QTableWidget(object_box);
  buildObjectTable(images_dir);
  object_layout->addWidget(objects_, 1);
  layout->addWidget(object_box, 3);

  // The places (from-human's target).
  auto* place_box = new QGroupBox(tr("Target place"), this);
  place_box_ = place_box;
  auto* place_layout = new QVBoxLayout(place_box);
  places_ = new QTableWidget(place_box);
  buildPlaceTable();
  place_layout->addWidget(places_, 1);
  auto* place_default = new QPushButton(tr("Scenario's place"), place_box);
  place_default->setToolTip(tr("Use the place the scenario names"));
  place_layout->addWidget(place_default, 0, Qt::AlignLeft);
  layout->addWidget(place_box, 1);

  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  layout->addWidget(summary_);

  // The controls. Actions, so the window puts the same ones in its toolbar and menu.
  start_action_ = new QAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("Start"), this);
  start_action_->setShortcut(QKeySequence(Qt::Key_F5));
  start_action_->setToolTip(tr("Start the chosen task (F5)"));
  pause_action_ = new QAction(style()->standardIcon(QStyle::SP_MediaPause), tr("Pause"), this);
  pause_action_->setShortcut(QKeySequence(Qt::Key_F6));
  pause_action_->setToolTip(tr("Pause or resume the episode (F6)"));
  abort_action_ = new QAction(style()->standardIcon(QStyle::SP_MediaStop), tr("Abort"), this);
  abort_action_->setShortcut(QKeySequence(Qt::Key_F8));
  abort_action_->setToolTip(tr("Abort the episode: the robot ends safely and goes home (F8)"));
  auto* buttons = new QHBoxLayout;
  for (QAction* action : {start_action_, pause_action_, abort_action_}) {
    action->setShortcutContext(Qt::WindowShortcut);
    addAction(action);  // shortcuts work wherever the panel's window is active
    auto* button = new QToolButton(this);
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    buttons->addWidget(button);
  }
  layout->addLayout(buttons);

  connect(start_action_, &QAction::triggered, this, [this] { emit startRequested(choice()); });
  connect(pause_action_, &QAction::triggered, this, &TaskPanel::onPauseTriggered);
  connect(abort_action_, &QAction::triggered, this, &TaskPanel::abortRequested);
  connect(to_human_, &QRadioButton::toggled, this, [this] {
    updateEnabled();
    updateSummary();
    emit choiceChanged();
  });
  connect(filter_, &QLineEdit::textChanged, this, &TaskPanel::applyFilter);
  connect(object_default, &QPushButton::clicked, this, [this] { selectObject(QString()); });
  connect(place_default, &QPushButton::clicked, this, [this] { selectPlace(QString()); });
  for (QTableWidget* table : {objects_, places_})
    connect(table->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
      updateSummary();
      emit choiceChanged();
    });

  updateEnabled();
  updateSummary();
}

double TaskPanel::narrowestWidth(const task::ObjectInfo& object) {
  // size_m holds a cylinder's diameter in x and y (workcell.cpp), so one rule fits both.
  return std::min(object.size_m.x(), object.size_m.y());
}

bool TaskPanel::fitsGripper(const task::ObjectInfo& object, double open_width_m) {
  // 1 µm below the limit: 0.10 − 0.01 is 0.0900…01 in binary, and "exactly 90 mm" must not fit.
  return narrowestWidth(object) < open_width_m - kGripClearanceM - 1e-6;
}

QString TaskPanel::thumbnailFile(const task::ObjectInfo& object, const QDir& images_dir) {
  if (!object.textured)
    return {};
  const QString stem =
      QStringLiteral("%1-%2-").arg(object.id).arg(QString::fromStdString(object.name));
  // The face an operator recognises first: a box's side, a cylinder's label.
  for (const char* face : {"side", "label", "top", "end"}) {
    const QString file = images_dir.filePath(stem + QLatin1String(face) + QLatin1String(".png"));
    if (QFileInfo::exists(file))
      return file;
  }
  const QStringList any =
      images_dir.entryList({stem + QLatin1String("*.png")}, QDir::Files, QDir::Name);
  return any.isEmpty() ? QString() : images_dir.filePath(any.front());
}

QPixmap TaskPanel::thumbnail(const task::ObjectInfo& object, const QString& image_file,
                             int size_px) {
  QPixmap pixmap(size_px, size_px);
  pixmap.fill(Qt::transparent);
  QPainter p(&pixmap);
  p.setRenderHint(QPainter::Antialiasing);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  if (!image_file.isEmpty()) {
    const QImage image(image_file);
    if (!image.isNull()) {
      const QImage scaled =
          image.scaled(size_px, size_px, Qt::KeepAspectRatio, Qt::SmoothTransformation);
      p.drawImage((size_px - scaled.width()) / 2, (size_px - scaled.height()) / 2, scaled);
      return pixmap;
    }
  }
  // A swatch: the object seen from the front and a little above, to scale, in its colour.
  const QColor colour = QColor::fromRgbF(static_cast<float>(object.colour_rgb.x()),
                                         static_cast<float>(object.colour_rgb.y()),
                                         static_cast<float>(object.colour_rgb.z()));
  const QColor top = colour.lighter(130);
  const QColor outline = colour.darker(180);
  const double margin = 2.0;
  const double w_m = std::max(object.size_m.x(), 1e-3);
  const double h_m = std::max(object.size_m.z(), 1e-3);
  p.setPen(QPen(outline, 1.0));
  if (object.shape == "cylinder") {
    const double e_m = 0.3 * w_m;  // the ellipses' height: seen from ~17° above
    const double scale = (size_px - 2 * margin) / std::max(w_m, h_m + e_m);
    const double w = w_m * scale, h = h_m * scale, e = e_m * scale;
    const QPointF origin((size_px - w) / 2.0, (size_px - h - e) / 2.0);
    QPainterPath body;
    body.moveTo(origin + QPointF(0, e / 2));
    body.lineTo(origin + QPointF(0, e / 2 + h));
    body.arcTo(QRectF(origin + QPointF(0, h), QSizeF(w, e)), 180, 180);
    body.lineTo(origin + QPointF(w, e / 2));
    body.closeSubpath();
    p.setBrush(colour);
    p.drawPath(body);
    p.setBrush(top);
    p.drawEllipse(QRectF(origin, QSizeF(w, e)));
  } else {
    const double d_m = 0.3 * object.size_m.y();  // the top face's depth, foreshortened
    const double scale = (size_px - 2 * margin) / std::max(w_m + d_m, h_m + d_m);
    const double w = w_m * scale, h = h_m * scale, d = d_m * scale;
    const QPointF origin((size_px - w - d) / 2.0, (size_px - h - d) / 2.0);
    const QPointF front_tl = origin + QPointF(0, d);
    p.setBrush(top);
    p.drawPolygon(QPolygonF({front_tl, front_tl + QPointF(d, -d), front_tl + QPointF(d + w, -d),
                             front_tl + QPointF(w, 0)}));
    p.setBrush(colour.darker(120));
    p.drawPolygon(QPolygonF({front_tl + QPointF(w, 0), front_tl + QPointF(w + d, -d),
                             front_tl + QPointF(w + d, h - d), front_tl + QPointF(w, h)}));
    p.setBrush(colour);
    p.drawRect(QRectF(front_tl, QSizeF(w, h)));
  }
  return pixmap;
}

void TaskPanel::buildObjectTable(const QDir& images_dir) {
  setupTable(objects_, {tr("Object"), tr("Size (mm)"), tr("Mass (g)"), tr("Graspable")});
  objects_->setIconSize(QSize(kThumbnailPx, kThumbnailPx));
  objects_->verticalHeader()->setDefaultSectionSize(kThumbnailPx + 4);
  objects_->setRowCount(static_cast<int>(cell_.objects.size()));
  const int max_mm = mm(open_width_m_ - kGripClearanceM);
  for (int row = 0; row < objects_->rowCount(); ++row) {
    const task::ObjectInfo& o = cell_.objects[static_cast<std::size_t>(row)];
    const QString name = QString::fromStdString(o.name);
    const QString file = thumbnailFile(o, images_dir);
    auto* item = readOnlyItem(QStringLiteral("%1  %2").arg(o.id).arg(name));
    item->setIcon(QIcon(thumbnail(o, file)));
    item->setData(kObjectIdRole, o.id);
    item->setData(kThumbnailFileRole, file);
    item->setToolTip(o.textured ? tr("Textured: found by its features (SIFT)")
                                : tr("Plain: found by its colour"));
    objects_->setItem(row, 0, item);

    const QString size =
        o.shape == "cylinder"
            ? tr("⌀%1 × %2").arg(mm(o.size_m.x())).arg(mm(o.size_m.z()))
            : tr("%1 × %2 × %3").arg(mm(o.size_m.x())).arg(mm(o.size_m.y())).arg(mm(o.size_m.z()));
    objects_->setItem(row, 1, readOnlyItem(size));
    auto* mass = readOnlyItem(QString::number(mm(o.mass_kg)));  // kg → g: the same ×1000
    mass->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    objects_->setItem(row, 2, mass);

    const bool fits = fitsGripper(o, open_width_m_);
    item->setData(kGraspableRole, fits);
    auto* grasp = readOnlyItem(fits ? tr("yes") : tr("no: %1 mm wide").arg(mm(narrowestWidth(o))));
    grasp->setForeground(fits ? QColor(0x1b, 0x7f, 0x2a) : QColor(0xb0, 0x00, 0x20));
    grasp->setToolTip(tr("Narrowest horizontal extent %1 mm; the open gripper takes up to %2 mm")
                          .arg(mm(narrowestWidth(o)))
                          .arg(max_mm));
    objects_->setItem(row, 3, grasp);
  }
  objects_->resizeColumnsToContents();
}

void TaskPanel::buildPlaceTable() {
  setupTable(places_, {tr("ID"), tr("Name"), tr("Position (mm)"), tr("Description")});
  places_->setRowCount(static_cast<int>(cell_.places.size()));
  for (int row = 0; row < places_->rowCount(); ++row) {
    const task::PlaceInfo& pl = cell_.places[static_cast<std::size_t>(row)];
    auto* id = readOnlyItem(QString::number(pl.id));
    id->setData(kObjectIdRole, pl.id);
    places_->setItem(row, 0, id);
    places_->setItem(row, 1, readOnlyItem(QString::fromStdString(pl.name)));
    places_->setItem(row, 2,
                     readOnlyItem(tr("%1, %2, %3")
                                      .arg(mm(pl.p_world.x()))
                                      .arg(mm(pl.p_world.y()))
                                      .arg(mm(pl.p_world.z()))));
    places_->setItem(row, 3, readOnlyItem(QString::fromStdString(pl.description)));
  }
  places_->resizeColumnsToContents();
}

int TaskPanel::rowOfObject(int id) const {
  for (int row = 0; row < objects_->rowCount(); ++row)
    if (objects_->item(row, 0)->data(kObjectIdRole).toInt() == id)
      return row;
  return -1;
}

int TaskPanel::rowOfPlace(int id) const {
  for (int row = 0; row < places_->rowCount(); ++row)
    if (places_->item(row, 0)->data(kObjectIdRole).toInt() == id)
      return row;
  return -1;
}

void TaskPanel::applyFilter(const QString& raw) {
  const QString text = raw.trimmed();
  const bool by_id = allDigits(text);
  int visible = 0, last_visible = -1;
  for (int row = 0; row < objects_->rowCount(); ++row) {
    const task::ObjectInfo& o = cell_.objects[static_cast<std::size_t>(row)];
    const bool show = text.isEmpty() ||
                      (by_id ? QString::number(o.id).startsWith(text)
                             : QString::fromStdString(o.name).contains(text, Qt::CaseInsensitive));
    objects_->setRowHidden(row, !show);
    if (show) {
      ++visible;
      last_visible = row;
    }
  }
  filter_message_->setVisible(false);
  if (text.isEmpty())
    return;
  // An exact ID or name wins ("1" is juice-box, not the ten-somethings); else a single match.
  if (const task::ObjectInfo* exact = cell_.findObject(text.toStdString())) {
    selectRow(objects_, rowOfObject(exact->id));
  } else if (visible == 1) {
    selectRow(objects_, last_visible);
  } else if (visible == 0) {
    objects_->clearSelection();
    filter_message_->setText(tr("no object '%1' in the object database").arg(text));
    filter_message_->setVisible(true);
  } else if (const int row = selectedRow(objects_); row >= 0 && objects_->isRowHidden(row)) {
    objects_->clearSelection();
  }
}

bool TaskPanel::setTask(const QString& task) {
  if (task == kToHuman)
    to_human_->setChecked(true);
  else if (task == kFromHuman)
    from_human_->setChecked(true);
  else
    return false;
  return true;
}

bool TaskPanel::selectObject(const QString& id_or_name, QString* error) {
  const QString text = id_or_name.trimmed();
  if (text.isEmpty()) {
    objects_->clearSelection();
    return true;
  }
  const task::ObjectInfo* o = cell_.findObject(text.toStdString());
  if (!o) {
    if (error)
      *error = tr("no object '%1' in the object database").arg(text);
    return false;
  }
  {
    // Show every row again so the chosen one is visible whatever was typed before.
    const QSignalBlocker block(filter_);
    filter_->clear();
  }
  applyFilter(QString());
  selectRow(objects_, rowOfObject(o->id));
  return true;
}

bool TaskPanel::selectPlace(const QString& id_or_name, QString* error) {
  const QString text = id_or_name.trimmed();
  if (text.isEmpty()) {
    places_->clearSelection();
    return true;
  }
  const task::PlaceInfo* pl = cell_.findPlace(text.toStdString());
  if (!pl) {
    if (error)
      *error = tr("no place '%1' in the workcell").arg(text);
    return false;
  }
  selectRow(places_, rowOfPlace(pl->id));
  return true;
}

bool TaskPanel::select(const TaskChoice& choice, QString* error) {
  QStringList problems;
  if (!choice.task.isEmpty() && !setTask(choice.task))
    problems << tr("unknown task '%1' (to-human or from-human)").arg(choice.task);
  QString message;
  if (!selectObject(choice.object, &message))
    problems << message;
  if (!selectPlace(choice.place, &message))
    problems << message;
  if (error)
    *error = problems.join(QStringLiteral("; "));
  return problems.isEmpty();
}

TaskChoice TaskPanel::choice() const {
  TaskChoice c;
  c.task = to_human_->isChecked() ? kToHuman : kFromHuman;
  if (const int row = selectedRow(objects_); row >= 0)
    c.object = QString::fromStdString(cell_.objects[static_cast<std::size_t>(row)].name);
  // A place means something only when the robot puts the human's object down.
  if (const int row = selectedRow(places_); row >= 0 && c.task == kFromHuman)
    c.place = QString::fromStdString(cell_.places[static_cast<std::size_t>(row)].name);
  return c;
}

void TaskPanel::setSessionState(SessionState state) {
  state_ = state;
  updateEnabled();
}

void TaskPanel::onPauseTriggered() {
  if (state_ == SessionState::Running)
    emit pauseRequested();
  else if (state_ == SessionState::Paused)
    emit resumeRequested();
}

void TaskPanel::updateEnabled() {
  const bool idle = state_ == SessionState::Idle || state_ == SessionState::Finished;
  start_action_->setEnabled(idle);
  pause_action_->setEnabled(!idle);
  abort_action_->setEnabled(!idle);
  const bool paused = state_ == SessionState::Paused;
  pause_action_->setText(paused ? tr("Resume") : tr("Pause"));
  pause_action_->setIcon(
      style()->standardIcon(paused ? QStyle::SP_MediaPlay : QStyle::SP_MediaPause));
  // The choice applies at Start: while an episode runs it cannot change.
  to_human_->setEnabled(idle);
  from_human_->setEnabled(idle);
  filter_->setEnabled(idle);
  objects_->setEnabled(idle);
  place_box_->setEnabled(idle && from_human_->isChecked());
}

void TaskPanel::updateSummary() {
  const TaskChoice c = choice();
  const QString object = c.object.isEmpty() ? tr("the scenario's object") : c.object;
  const QString place = c.place.isEmpty() ? tr("the scenario's place") : c.place;
  summary_->setText(
      c.task == kToHuman
          ? tr("Start brings %1 to the human.").arg(object)
          : tr("Start takes %1 from the human and puts it on %2.").arg(object, place));
}

}  // namespace handover::console
