#pragma once
// One camera image of the console (001 Fig. 7/10: the eye-in-hand camera's raw colour and depth
// above, the processed view below, the fixed overview camera): the newest frame scaled to fit
// with its aspect kept, its title and frame rate in a corner, a placeholder without one.

#include <QImage>
#include <QString>
#include <QWidget>
#include <array>
#include <cstdint>

#include "gui/session/session_types.h"

namespace handover::console {

class CameraPane : public QWidget {
  Q_OBJECT

 public:
  explicit CameraPane(QString title, QWidget* parent = nullptr);

  /// Shows `image` (implicitly shared: no copy) and counts its exposure stamp for the rate.
  /// A null image clears the pane. A stamp earlier than the previous one (a new episode)
  /// starts the rate over.
  void setImage(const PaneImage& image);
  /// No image: the placeholder is shown, the rate starts over.
  void clear();
  /// The pane's frame rate: frames per second of exposure time over the last ~1 s of the
  /// frames it was given; 0 with fewer than two.
  double framesPerSecond() const;
  /// Shown when there is no image (e.g. tr("no overview camera on a real robot")).
  void setPlaceholder(QString text);

  const QString& title() const { return title_; }
  const QString& placeholder() const { return placeholder_; }
  bool hasImage() const { return !image_.isNull(); }
  const QImage& image() const { return image_; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int width) const override;

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// Where the image goes: the largest rectangle of its aspect inside the widget, centred.
  QRect imageRect() const;

  QString title_;
  QString placeholder_;
  QImage image_;
  std::uint64_t serial_ = 0;
  // The image scaled to imageRect(), in the screen's native format, redrawn only when the
  // image or the size changed: other repaints (exposes, a paused session) are a plain blit,
  // and its buffer is reused across frames (no allocation while the size stays).
  QImage scaled_;
  bool scaled_valid_ = false;
  // Exposure stamps of the last frames (a ring): the rate over the last second.
  static constexpr int kStampCapacity = 128;
  std::array<double, kStampCapacity> stamps_{};
  int stamp_count_ = 0, stamp_next_ = 0;
};

}  // namespace handover::console
