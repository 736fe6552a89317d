#include "ui/studio/cluster_colours.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fc::ui {

QColor clusterColour(int cluster) {
  if (cluster < 0) return QColor(150, 150, 150);
  // Hues spread by the golden angle so neighbouring indices differ strongly.
  static const std::array<QColor, 16> table = [] {
    std::array<QColor, 16> t;
    for (int i = 0; i < 16; ++i) t[i] = QColor::fromHsvF(std::fmod(i * 0.381966, 1.0), i % 2 ? 0.55 : 0.8, i % 3 ? 0.95 : 0.8);
    return t;
  }();
  return table[size_t(cluster) % table.size()];
}

QRgb heatColour(double v) {
  v = std::clamp(v, 0.0, 1.0);
  struct Stop { double t; int r, g, b; };
  static const Stop stops[] = {{0.0, 20, 24, 82}, {0.35, 120, 28, 109}, {0.65, 222, 73, 44}, {1.0, 252, 230, 90}};
  for (int i = 0; i < 3; ++i) {
    if (v <= stops[i + 1].t) {
      const double a = (v - stops[i].t) / (stops[i + 1].t - stops[i].t);
      return qRgb(int(stops[i].r + a * (stops[i + 1].r - stops[i].r)), int(stops[i].g + a * (stops[i + 1].g - stops[i].g)),
                  int(stops[i].b + a * (stops[i + 1].b - stops[i].b)));
    }
  }
  return qRgb(stops[3].r, stops[3].g, stops[3].b);
}

std::vector<QRgb> labelColours(const std::vector<int>& labels, int highlighted) {
  std::vector<QRgb> out(labels.size());
  for (size_t i = 0; i < labels.size(); ++i) {
    QColor c = clusterColour(labels[i]);
    if (highlighted >= -1 && labels[i] != highlighted) c = c.darker(260);  // dim the others
    out[i] = c.rgb();
  }
  return out;
}

}  // namespace fc::ui
