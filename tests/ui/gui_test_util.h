#pragma once
// Pixel helpers for GUI tests: what fraction of a grabbed view is the avatar, how much two
// grabs differ. Thresholds live in the tests; these only measure.
#include <QColor>
#include <QImage>

namespace fc::test {

// Fraction of pixels farther than `tol` (max channel difference) from `bg`.
double fractionDifferentFrom(const QImage& img, const QColor& bg, int tol = 24);

// Fraction of pixels whose colour differs by more than `tol` between two same-size images.
double fractionChanged(const QImage& a, const QImage& b, int tol = 24);

// Fraction of pixels that look like the texture's skin tones (R > G > B, warm, bright).
double fractionSkinTone(const QImage& img);

}  // namespace fc::test
