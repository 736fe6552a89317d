#pragma once
// Pixel helpers for GUI tests: what fraction of a grabbed view is the avatar, how much two
// grabs differ. Thresholds live in the tests; these only measure.
#include <QColor>
#include <QImage>
#include <QPoint>

class QWidget;

namespace fc::test {

// Fraction of pixels farther than `tol` (max channel difference) from `bg`.
double fractionDifferentFrom(const QImage& img, const QColor& bg, int tol = 24);

// Fraction of pixels whose colour differs by more than `tol` between two same-size images.
double fractionChanged(const QImage& a, const QImage& b, int tol = 24);

// Fraction of pixels that look like the texture's skin tones (R > G > B, warm, bright).
double fractionSkinTone(const QImage& img);

// Mouse input as a user gives it, sent straight to the widget (no window manager under Xvfb).
void sendClick(QWidget* target, QPoint at);
// Press at `from`, `steps` moves to `to` with the button held, release at `to`.
void sendDrag(QWidget* target, QPoint from, QPoint to, Qt::MouseButton button = Qt::LeftButton, int steps = 10);

}  // namespace fc::test
