#include "gui/widgets/camera_pane.h"

#include <QPaintEvent>
#include <QPainter>
#include <QResizeEvent>
#include <algorithm>
#include <cmath>
#include <utility>

namespace handover::console {

namespace {
/// The rate is measured over this much exposure time.
constexpr double kRateWindowS = 1.0;
const QColor kBackground(24, 24, 24);
}  // namespace

CameraPane::CameraPane(QString title, QWidget* parent)
    : QWidget(parent), title_(std::move(title)), placeholder_(tr("no image")) {
  setAttribute(Qt::WA_OpaquePaintEvent);  // paintEvent fills every pixel
  QSizePolicy policy(QSizePolicy::Preferred, QSizePolicy::Preferred);
  policy.setHeightForWidth(true);
  setSizePolicy(policy);
}

void CameraPane::setImage(const PaneImage& image) {
  if (image.image.isNull()) {
    clear();
    return;
  }
  const bool new_frame = image.serial != serial_ || image.serial == 0;
  if (new_frame) {
    const int newest = (stamp_next_ + kStampCapacity - 1) % kStampCapacity;
    if (stamp_count_ > 0 && image.stamp_s < stamps_[static_cast<std::size_t>(newest)])
      stamp_count_ = stamp_next_ = 0;  // the clock went back: a new episode
    stamps_[static_cast<std::size_t>(stamp_next_)] = image.stamp_s;
    stamp_next_ = (stamp_next_ + 1) % kStampCapacity;
    stamp_count_ = std::min(stamp_count_ + 1, kStampCapacity);
  }
  serial_ = image.serial;
  image_ = image.image;  // shared, not copied
  scaled_valid_ = false;
  update();
}

void CameraPane::clear() {
  image_ = QImage();
  serial_ = 0;
  stamp_count_ = stamp_next_ = 0;
  scaled_valid_ = false;
  update();
}

double CameraPane::framesPerSecond() const {
  if (stamp_count_ < 2)
    return 0.0;
  const auto at = [&](int back) {  // back = 0: the newest
    return stamps_[static_cast<std::size_t>((stamp_next_ - 1 - back + 2 * kStampCapacity) %
                                            kStampCapacity)];
  };
  const double newest = at(0);
  int n = 1;
  // 1e-9: stamps a whole number of periods apart must not drop out by rounding.
  while (n < stamp_count_ && at(n) >= newest - kRateWindowS - 1e-9)
    ++n;
  if (n < 2)
    n = 2;  // frames farther apart than the window: the rate of the last two
  const double span = newest - at(n - 1);
  return span > 0.0 ? (n - 1) / span : 0.0;
}

void CameraPane::setPlaceholder(QString text) {
  placeholder_ = std::move(text);
  if (image_.isNull())
    update();
}

QSize CameraPane::sizeHint() const {
  return QSize(320, 240);
}

QSize CameraPane::minimumSizeHint() const {
  return QSize(80, 60);
}

int CameraPane::heightForWidth(int width) const {
  if (image_.isNull() || image_.width() <= 0)
    return width * 3 / 4;
  return static_cast<int>(
      std::lround(static_cast<double>(width) * image_.height() / image_.width()));
}

QRect CameraPane::imageRect() const {
  if (image_.isNull())
    return QRect();
  const QSize fitted = image_.size().scaled(size(), Qt::KeepAspectRatio);
  return QRect(QPoint((width() - fitted.width()) / 2, (height() - fitted.height()) / 2), fitted);
}

void CameraPane::resizeEvent(QResizeEvent* event) {
  scaled_valid_ = false;
  QWidget::resizeEvent(event);
}

void CameraPane::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), kBackground);
  const QFontMetrics fm = painter.fontMetrics();
  if (!image_.isNull()) {
    const QRect target = imageRect();
    if (!target.isEmpty()) {
      const qreal dpr = devicePixelRatioF();
      const QSize pixels(static_cast<int>(std::lround(target.width() * dpr)),
                         static_cast<int>(std::lround(target.height() * dpr)));
      if (!scaled_valid_ || scaled_.size() != pixels) {
        // Scaled once per image (nearest neighbour: a camera view needs no smoothing), into a
        // buffer that is reused while the size stays.
        if (scaled_.size() != pixels)
          scaled_ = QImage(pixels, QImage::Format_RGB32);
        scaled_.setDevicePixelRatio(1.0);
        {
          QPainter scaler(&scaled_);
          scaler.drawImage(QRect(QPoint(0, 0), pixels), image_);
        }
        scaled_.setDevicePixelRatio(dpr);
        scaled_valid_ = true;
      }
      painter.drawImage(target.topLeft(), scaled_);
    }
  } else {
    painter.setPen(QColor(160, 160, 160));
    painter.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
                     placeholder_);
  }
  // Title and rate in the top-left corner, on a dark box so they read on any image.
  const double fps = framesPerSecond();
  const QString caption = fps > 0.0 ? tr("%1  %2 fps").arg(title_).arg(fps, 0, 'f', 1) : title_;
  const QRect box(4, 4, fm.horizontalAdvance(caption) + 8, fm.height() + 4);
  painter.fillRect(box, QColor(0, 0, 0, 160));
  painter.setPen(Qt::white);
  painter.drawText(box.adjusted(4, 2, -4, -2), Qt::AlignLeft | Qt::AlignVCenter, caption);
}

}  // namespace handover::console
