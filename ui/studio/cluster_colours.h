#pragma once
// Colours of the rig's clusters (legend, markers, vertex colouring) and of influence heat maps.
#include "core/rig/rig.h"

#include <QColor>
#include <QRgb>

#include <vector>

namespace fc::ui {

// A distinct colour per feature point (index in extendedFeaturePoints(), cycles after 16);
// grey for -1. Keyed to the point, not to its place in the rig's list: clearing or adding
// one point never re-colours the others.
QColor featureColour(int feature);
// The colour of cluster k of `rig`: its feature point's colour; grey outside every cluster.
// The markers, the tables, the cluster list and the mesh colouring all use this one.
QColor clusterColour(const Rig& rig, int cluster);
std::vector<QColor> clusterPalette(const Rig& rig);
// Heat-map colour for an influence value (clamped to [0, 1]): dark blue → red → yellow.
QRgb heatColour(double value);
// Per-vertex colours from cluster labels; with `only`, for those vertices only (in that
// order: the points a preview draws). A table lookup per vertex: cheap at millions.
// `palette[k]` is cluster k's colour (clusterPalette).
std::vector<QRgb> labelColours(const std::vector<int>& labels, const std::vector<QColor>& palette, int highlighted = -2,
                               const std::vector<int>& only = {});

}  // namespace fc::ui
