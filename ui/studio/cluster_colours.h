#pragma once
// Colours of the rig's clusters (legend, markers, vertex colouring) and of influence heat maps.
#include <QColor>
#include <QRgb>

#include <vector>

namespace fc::ui {

// A distinct colour per cluster index (cycles after 16); grey for -1 (outside every cluster).
QColor clusterColour(int cluster);
// Heat-map colour for an influence value (clamped to [0, 1]): dark blue → red → yellow.
QRgb heatColour(double value);
// Per-vertex colours from cluster labels.
std::vector<QRgb> labelColours(const std::vector<int>& labels, int highlighted = -2);

}  // namespace fc::ui
