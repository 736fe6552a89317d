#include "ui/studio/cluster_colours.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fc::ui {

QColor featureColour(int cluster) {
  if (cluster < 0) return QColor(150, 150, 150);
  // Hues spread by the golden angle so neighbouring indices differ strongly.
  static const std::array<QColor, 16> table = [] {
    std::array<QColor, 16> t;
    for (int i = 0; i < 16; ++i) t[i] = QColor::fromHsvF(std::fmod(i * 0.381966, 1.0), i % 2 ? 0.55 : 0.8, i % 3 ? 0.95 : 0.8);
    return t;
  }();
  return table[size_t(cluster) % table.size()];
}

QColor clusterColour(const Rig& rig, int cluster) {
  if (cluster < 0 || cluster >= rig.featureCount()) return featureColour(-1);
  return featureColour(rig.correspondences[size_t(cluster)].feature);
}

std::vector<QColor> clusterPalette(const Rig& rig) {
  std::vector<QColor> out(size_t(rig.featureCount()));
  for (int k = 0; k < rig.featureCount(); ++k) out[size_t(k)] = clusterColour(rig, k);
  return out;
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

std::vector<QRgb> labelColours(const std::vector<int>& labels, const std::vector<QColor>& palette, int highlighted,
                               const std::vector<int>& only) {
  // One entry per cluster (+ the grey of -1), made once per call instead of a QColor per vertex.
  const size_t k = palette.size();
  std::vector<QRgb> normal(k + 1), dimmed(k + 1);
  normal[0] = featureColour(-1).rgb();
  dimmed[0] = featureColour(-1).darker(260).rgb();
  for (size_t c = 0; c < k; ++c) {
    normal[c + 1] = palette[c].rgb();
    dimmed[c + 1] = palette[c].darker(260).rgb();  // the others, when one cluster is highlighted
  }
  auto colourOf = [&](int label) {
    const size_t slot = label < 0 || size_t(label) >= k ? 0 : size_t(label) + 1;
    return highlighted >= -1 && label != highlighted ? dimmed[slot] : normal[slot];
  };
  const size_t n = only.empty() ? labels.size() : only.size();
  std::vector<QRgb> out(n);
  for (size_t i = 0; i < n; ++i) out[i] = colourOf(labels[only.empty() ? i : size_t(only[i])]);
  return out;
}

}  // namespace fc::ui
