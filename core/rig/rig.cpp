#include "core/rig/rig.h"

#include <array>
#include <utility>

namespace fc {
namespace {

const std::array<std::pair<WidthRule, const char*>, 7> kRuleNames{{
    {WidthRule::Mahalanobis, "mahalanobis"},
    {WidthRule::MahalanobisLength, "mahalanobis-length"},
    {WidthRule::MahalanobisAnisotropic, "mahalanobis-anisotropic"},
    {WidthRule::Constant, "constant"},
    {WidthRule::AverageDistance, "average-distance"},
    {WidthRule::Distribution, "distribution"},
    {WidthRule::Manual, "manual"},
}};

const std::vector<int>& emptyLabels() {
  static const std::vector<int> empty;
  return empty;
}

}  // namespace

const char* widthRuleName(WidthRule rule) {
  for (const auto& [r, name] : kRuleNames)
    if (r == rule) return name;
  return "unknown";
}

std::optional<WidthRule> parseWidthRule(const std::string& name) {
  for (const auto& [r, n] : kRuleNames)
    if (name == n) return r;
  return std::nullopt;
}

const std::vector<WidthRule>& computedWidthRules() {
  static const std::vector<WidthRule> rules{WidthRule::Mahalanobis,     WidthRule::MahalanobisLength,
                                            WidthRule::MahalanobisAnisotropic, WidthRule::Constant,
                                            WidthRule::AverageDistance, WidthRule::Distribution};
  return rules;
}

bool KMeansOptions::operator==(const KMeansOptions& o) const {
  return maxIterations == o.maxIterations && tolerance == o.tolerance && pinCentres == o.pinCentres &&
         influenceRadius == o.influenceRadius && seed == o.seed && sampleSize == o.sampleSize;
}

const std::vector<int>& Rig::labels() const { return labels_ ? *labels_ : emptyLabels(); }

void Rig::setLabels(std::vector<int> labels) {
  labels_ = std::make_shared<const std::vector<int>>(std::move(labels));
}

double Rig::effectiveSigma(int k) const {
  auto it = overrides.find(k);
  if (it != overrides.end()) return it->second;
  return k >= 0 && k < int(widths.size()) ? widths[k].sigma : 0.0;
}

WidthRule Rig::effectiveRule(int k) const {
  if (overrides.count(k)) return WidthRule::Manual;
  return k >= 0 && k < int(widths.size()) ? widths[k].rule : widthRule;
}

bool Rig::operator==(const Rig& o) const {
  return mesh == o.mesh && correspondences == o.correspondences && clustering == o.clustering &&
         widthRule == o.widthRule && widthOptions == o.widthOptions && widths == o.widths &&
         overrides == o.overrides && rbf == o.rbf && labels() == o.labels();
}

}  // namespace fc
