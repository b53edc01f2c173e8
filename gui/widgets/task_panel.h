#pragma once
// The operator's task choice (issue 5): to the human (an object of the object database) or from
// the human (a target place), and the Start / Pause-Resume / Abort controls. The emergency stop
// is the main window's, always visible, never here.
//
// The panel owns no session: it emits requests, and the window tells it the session's state
// (setSessionState), which alone decides what is enabled. Operator mistakes (an unknown ID in
// the search field, on the command line) are reported as messages, never thrown.

#include <QDir>
#include <QMetaType>
#include <QPixmap>
#include <QString>
#include <QWidget>

#include "engine/task/workcell.h"
#include "gui/session/session_types.h"

class QAction;
class QLabel;
class QLineEdit;
class QRadioButton;
class QTableWidget;
class QToolButton;

namespace handover::console {

/// What Start runs. Empty object / place: the scenario's.
struct TaskChoice {
  QString task = QStringLiteral("from-human");  ///< "to-human" / "from-human".
  QString object;                               ///< Object name (or ID) of the object database.
  QString place;                                ///< Place name (or ID); from-human only.
  friend bool operator==(const TaskChoice&, const TaskChoice&) = default;
};

class TaskPanel : public QWidget {
  Q_OBJECT

 public:
  /// Clearance the open fingers need around an object: the widest graspable object is the
  /// opening minus this. 1 cm, the same as the vision's Grip_width of 000 Eq. 4
  /// (vision::GripperGeometry::grip_width_m = 0.09 m for the 0.10 m opening).
  static constexpr double kGripClearanceM = 0.01;
  /// Thumbnails' edge, pixels.
  static constexpr int kThumbnailPx = 48;
  /// Item data roles of the object table's first column.
  static constexpr int kObjectIdRole = Qt::UserRole + 1;
  static constexpr int kThumbnailFileRole = Qt::UserRole + 2;  ///< "" for a drawn swatch.
  static constexpr int kGraspableRole = Qt::UserRole + 3;      ///< bool.

  /// `images_dir`: the object database's images (default resourceDir()/object_db/images).
  explicit TaskPanel(const task::Workcell& cell, QWidget* parent = nullptr);
  TaskPanel(const task::Workcell& cell, const QDir& images_dir, QWidget* parent = nullptr);

  /// Whether the object fits the gripper: its narrowest horizontal extent (the fingers close
  /// horizontally around an upright object) is below the opening minus kGripClearanceM.
  static bool fitsGripper(const task::ObjectInfo& object, double open_width_m);
  /// The narrowest horizontal extent (box: min(x, y); cylinder: its diameter).
  static double narrowestWidth(const task::ObjectInfo& object);
  /// The object's image in `images_dir` (<id>-<name>-<face>.png; side or label preferred), or
  /// "" when it has none.
  static QString thumbnailFile(const task::ObjectInfo& object, const QDir& images_dir);
  /// A thumbnail: the image file scaled into the square, or a swatch of the object's shape
  /// drawn in its colour.
  static QPixmap thumbnail(const task::ObjectInfo& object, const QString& image_file,
                           int size_px = kThumbnailPx);

  void setSessionState(SessionState state);
  SessionState sessionState() const { return state_; }

  /// Preselects (command line, settings). Unknown object or place: that part stays as it was,
  /// `error` says why and false is returned.
  bool select(const TaskChoice& choice, QString* error = nullptr);
  TaskChoice choice() const;

  /// By ID or name (case-insensitive); "" selects "the scenario's". False and a message
  /// naming the text for an unknown one.
  bool selectObject(const QString& id_or_name, QString* error = nullptr);
  bool selectPlace(const QString& id_or_name, QString* error = nullptr);
  /// "to-human" / "from-human"; false for anything else.
  bool setTask(const QString& task);

  /// For the window's toolbar and menu (F5, F6, F8; window shortcuts).
  QAction* startAction() const { return start_action_; }
  QAction* pauseAction() const { return pause_action_; }
  QAction* abortAction() const { return abort_action_; }

  // The parts, for the window's layout and for tests.
  QTableWidget* objectTable() const { return objects_; }
  QTableWidget* placeTable() const { return places_; }
  QLineEdit* filterField() const { return filter_; }

 signals:
  void startRequested(const handover::console::TaskChoice& choice);
  void pauseRequested();
  void resumeRequested();
  void abortRequested();
  void choiceChanged();

 private:
  void buildObjectTable(const QDir& images_dir);
  void buildPlaceTable();
  void applyFilter(const QString& text);
  void onPauseTriggered();
  void updateEnabled();
  void updateSummary();
  int rowOfObject(int id) const;
  int rowOfPlace(int id) const;

  task::Workcell cell_;
  double open_width_m_;
  SessionState state_ = SessionState::Idle;

  QRadioButton* to_human_ = nullptr;
  QRadioButton* from_human_ = nullptr;
  QLineEdit* filter_ = nullptr;
  QLabel* filter_message_ = nullptr;
  QTableWidget* objects_ = nullptr;
  QTableWidget* places_ = nullptr;
  QWidget* place_box_ = nullptr;
  QLabel* summary_ = nullptr;
  QAction* start_action_ = nullptr;
  QAction* pause_action_ = nullptr;
  QAction* abort_action_ = nullptr;
};

}  // namespace handover::console

Q_DECLARE_METATYPE(handover::console::TaskChoice)
