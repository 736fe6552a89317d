#include "core/export/morph_targets.h"

#include <algorithm>
#include <stdexcept>

namespace fc {

PositionsF MorphTargetSet::offsets(const RbfDeformer& deformer, int t) const {
  const MorphTarget& m = targets.at(size_t(t));
  PositionsF out = PositionsF::Zero(deformer.vertexCount(), 3);
  out.col(m.axis) = deformer.weights().col(m.centre) * (m.sign * m.scale);
  return out;
}

MorphTargetSet morphTargetsFor(const Take& take, const std::vector<std::string>& centreNames) {
  const int k = take.featureCount;
  if (int(centreNames.size()) != k) throw std::invalid_argument("morphTargetsFor: one name per centre expected");
  static const char* kAxis[] = {"x", "y", "z"};
  MorphTargetSet set;
  for (int c = 0; c < k; ++c)
    for (int a = 0; a < 3; ++a)
      for (float sign : {1.0f, -1.0f}) {
        float largest = 0;
        for (const auto& f : take.frames) largest = std::max(largest, sign * f.displacements(c, a));
        if (!(largest > 0)) continue;  // this part never moves: no target
        set.targets.push_back({centreNames[size_t(c)] + "_" + kAxis[a] + (sign > 0 ? "+" : "-"), c, a, sign, largest});
      }
  set.weights.resize(Eigen::Index(take.frames.size()), Eigen::Index(set.targets.size()));
  for (size_t i = 0; i < take.frames.size(); ++i)
    for (size_t t = 0; t < set.targets.size(); ++t) {
      const MorphTarget& m = set.targets[t];
      const float part = std::max(0.0f, m.sign * take.frames[i].displacements(m.centre, m.axis));
      set.weights(Eigen::Index(i), Eigen::Index(t)) = std::min(1.0f, part / m.scale);
    }
  return set;
}

}  // namespace fc
