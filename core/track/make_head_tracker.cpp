#include "core/track/cylinder_head_tracker.h"
#include "core/track/feature_head_tracker.h"
#include "core/track/head_tracker.h"

#include <stdexcept>

namespace fc {

const char* toString(TrackStatus s) {
  switch (s) {
    case TrackStatus::Tracked: return "tracked";
    case TrackStatus::Lost: return "lost";
    case TrackStatus::Recovered: return "recovered";
  }
  return "lost";
}

std::unique_ptr<HeadTracker> makeHeadTracker(const std::string& method, const PinholeCamera& camera) {
  if (method == "chm") return std::make_unique<CylinderHeadTracker>(camera);
  if (method == "features") return std::make_unique<FeatureHeadTracker>(camera);
  throw std::invalid_argument("unknown tracking method '" + method + "' (expected chm or features)");
}

}  // namespace fc
