#include "ui/studio/live_source_view.h"

#include <QPainter>
#include <QPainterPath>

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace fc::ui {

QImage toQImage(const cv::Mat& bgr) {
  if (bgr.empty()) return {};
  cv::Mat rgb;
  if (bgr.channels() == 1) cv::cvtColor(bgr, rgb, cv::COLOR_GRAY2RGB);
  else cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return QImage(rgb.data, rgb.cols, rgb.rows, int(rgb.step), QImage::Format_RGB888).copy();
}

LiveSourceView::LiveSourceView(QWidget* parent) : QWidget(parent) {
  setObjectName("LiveSourceView");
  setMinimumSize(240, 180);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void LiveSourceView::setFrame(std::shared_ptr<const ClonedFrame> f) {
  frame_ = std::move(f);
  if (frame_ && !frame_->image.empty()) image_ = toQImage(frame_->image);
  update();
}

void LiveSourceView::clear(const QString& note) {
  frame_.reset();
  image_ = QImage();
  note_ = note;
  update();
}

void LiveSourceView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(24, 26, 30));
  p.setRenderHint(QPainter::Antialiasing);
  if (image_.isNull()) {
    p.setPen(QColor(180, 180, 180));
    p.drawText(rect(), Qt::AlignCenter,
               (note_.isEmpty() ? QString() : note_ + "\n\n") + tr("No live input.\nPick a source and press Start (F5)."));
    return;
  }
  // Fit the frame, keep its aspect ratio.
  const QSizeF s = QSizeF(image_.size()).scaled(size(), Qt::KeepAspectRatio);
  const QRectF target(QPointF((width() - s.width()) / 2, (height() - s.height()) / 2), s);
  const double k = s.width() / image_.width();
  p.save();
  if (mirrored_) {
    p.translate(target.center().x() * 2, 0);
    p.scale(-1, 1);
  }
  p.drawImage(target, image_);
  if (frame_) {
    auto toWidget = [&](double x, double y) { return QPointF(target.left() + x * k, target.top() + y * k); };
    // Head axes: 60 mm from the head centre along the head frame's x (red), y (green), z (blue).
    if (frame_->trackStatus != TrackStatus::Lost) {
      const PinholeCamera cam = PinholeCamera::forImage(image_.width(), image_.height());
      const Eigen::Vector3d o = frame_->pose.apply(Eigen::Vector3d::Zero());
      if (o.z() > 1) {
        const QPointF c = toWidget(cam.project(o).x(), cam.project(o).y());
        const QColor colours[3] = {QColor(235, 70, 60), QColor(80, 210, 90), QColor(70, 130, 240)};
        for (int a = 0; a < 3; ++a) {
          const Eigen::Vector3d tip = frame_->pose.apply(60.0 * Eigen::Vector3d::Unit(a));
          if (tip.z() <= 1) continue;
          const Eigen::Vector2d t = cam.project(tip);
          p.setPen(QPen(colours[a], 2));
          p.drawLine(c, toWidget(t.x(), t.y()));
        }
      }
    }
    for (size_t i = 0; i < frame_->imagePoints.size(); ++i) {
      // Points the tracker has not placed (yet) are NaN: nothing to draw.
      if (!std::isfinite(frame_->imagePoints[i].x) || !std::isfinite(frame_->imagePoints[i].y)) continue;
      const double conf = i < frame_->confidence.size() ? frame_->confidence[i] : 1.0;
      const QColor c = QColor::fromHsvF(0.33 * std::clamp(conf, 0.0, 1.0), 0.9, 1.0);
      p.setPen(QPen(Qt::black, 1));
      p.setBrush(c);
      p.drawEllipse(toWidget(frame_->imagePoints[i].x, frame_->imagePoints[i].y), 3.5, 3.5);
    }
  }
  p.restore();
  if (!frame_) return;
  // Read-out (never mirrored).
  const EulerDeg e = frame_->pose.euler();
  const QString status = QString::fromUtf8(toString(frame_->status));
  const QString text = tr("%1 · %2\nyaw %3°  pitch %4°  roll %5°")
                           .arg(status, QString::fromUtf8(toString(frame_->trackStatus)))
                           .arg(e.yaw, 0, 'f', 1)
                           .arg(e.pitch, 0, 'f', 1)
                           .arg(e.roll, 0, 'f', 1);
  QFont f = font();
  f.setBold(true);
  p.setFont(f);
  const QRectF box = p.boundingRect(rect().adjusted(8, 8, -8, -8), Qt::AlignLeft | Qt::AlignTop, text).adjusted(-6, -4, 6, 4);
  const bool lost = frame_->trackStatus == TrackStatus::Lost || frame_->status == CloneStatus::Lost ||
                    frame_->status == CloneStatus::Searching;
  p.setPen(Qt::NoPen);
  p.setBrush(lost ? QColor(170, 40, 30, 200) : QColor(20, 20, 20, 170));
  p.drawRoundedRect(box, 4, 4);
  p.setPen(Qt::white);
  p.drawText(box.adjusted(6, 4, -6, -4), Qt::AlignLeft | Qt::AlignTop, text);
}

}  // namespace fc::ui
