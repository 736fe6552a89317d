#include "gui_test_util.h"

#include <QApplication>
#include <QMouseEvent>
#include <QWidget>

#include <algorithm>
#include <cstdlib>

namespace fc::test {
namespace {
int channelDiff(QRgb a, QRgb b) {
  return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
}
}  // namespace

double fractionDifferentFrom(const QImage& img, const QColor& bg, int tol) {
  const QImage im = img.convertToFormat(QImage::Format_RGB32);
  long n = 0;
  for (int y = 0; y < im.height(); ++y) {
    const auto* row = reinterpret_cast<const QRgb*>(im.constScanLine(y));
    for (int x = 0; x < im.width(); ++x) n += channelDiff(row[x], bg.rgb()) > tol;
  }
  return double(n) / (double(im.width()) * im.height());
}

double fractionChanged(const QImage& a, const QImage& b, int tol) {
  if (a.size() != b.size()) return 1.0;
  const QImage ia = a.convertToFormat(QImage::Format_RGB32), ib = b.convertToFormat(QImage::Format_RGB32);
  long n = 0;
  for (int y = 0; y < ia.height(); ++y) {
    const auto* ra = reinterpret_cast<const QRgb*>(ia.constScanLine(y));
    const auto* rb = reinterpret_cast<const QRgb*>(ib.constScanLine(y));
    for (int x = 0; x < ia.width(); ++x) n += channelDiff(ra[x], rb[x]) > tol;
  }
  return double(n) / (double(ia.width()) * ia.height());
}

double fractionSkinTone(const QImage& img) {
  const QImage im = img.convertToFormat(QImage::Format_RGB32);
  long n = 0;
  for (int y = 0; y < im.height(); ++y) {
    const auto* row = reinterpret_cast<const QRgb*>(im.constScanLine(y));
    for (int x = 0; x < im.width(); ++x) {
      const int r = qRed(row[x]), g = qGreen(row[x]), b = qBlue(row[x]);
      n += r > 120 && r > g + 10 && g > b && r - b > 30;
    }
  }
  return double(n) / (double(im.width()) * im.height());
}

namespace {
void sendMouse(QWidget* target, QEvent::Type type, QPoint p, Qt::MouseButton button, Qt::MouseButtons held) {
  QMouseEvent e(type, QPointF(p), target->mapToGlobal(QPointF(p)), button, held, Qt::NoModifier);
  QApplication::sendEvent(target, &e);
}
}  // namespace

void sendClick(QWidget* target, QPoint at) {
  sendMouse(target, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  sendMouse(target, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
}

void sendDrag(QWidget* target, QPoint from, QPoint to, Qt::MouseButton button, int steps) {
  sendMouse(target, QEvent::MouseButtonPress, from, button, button);
  for (int i = 1; i <= steps; ++i) sendMouse(target, QEvent::MouseMove, from + (to - from) * i / steps, button, button);
  sendMouse(target, QEvent::MouseButtonRelease, to, button, Qt::NoButton);
}

}  // namespace fc::test
