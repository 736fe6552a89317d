#pragma once
// The live source frame with the tracker's overlay: the 12 (+4) feature points coloured by
// confidence, the head's axes projected with the tracked pose, the status and pose read-out.
#include "core/clone/clone_pipeline.h"

#include <QImage>
#include <QWidget>

#include <memory>

namespace fc::ui {

class LiveSourceView : public QWidget {
  Q_OBJECT
 public:
  explicit LiveSourceView(QWidget* parent = nullptr);
  void setFrame(std::shared_ptr<const ClonedFrame> f);
  // Back to the "no live input" card with `note` under it (after Stop, at the end of a file):
  // a frozen last frame looked like a live view that had hung.
  void clear(const QString& note = QString());
  void setMirrored(bool on) { mirrored_ = on; update(); }
  QSize sizeHint() const override { return {400, 300}; }
  const QImage& image() const { return image_; }

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
  std::shared_ptr<const ClonedFrame> frame_;
  QImage image_;
  bool mirrored_ = false;
  QString note_;
};

// cv::Mat BGR (CV_8UC3) → QImage (deep copy, RGB888).
QImage toQImage(const cv::Mat& bgr);

}  // namespace fc::ui
