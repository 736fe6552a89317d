#include "gui_test_util.h"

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

}  // namespace fc::test
