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
// Per-vertex colours from cluster labels; with `only`, for those vertices only (in that
// order: the points a preview draws). A table lookup per vertex: cheap at millions.
std::vector<QRgb> labelColours(const std::vector<int>& labels, int highlighted = -2, const std::vector<int>& only = {});

}  // namespace fc::ui
