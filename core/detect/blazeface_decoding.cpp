#include "core/detect/blazeface_decoding.h"

#include <cmath>

namespace fc {

void decodeBlazeFaceLayer(const float* scores, const float* reg, int cells, int perCell, float inputSize,
                          float minScore, std::vector<BlazeFaceRaw>& out) {
  // The logit threshold, so the exponential is only computed for anchors that pass.
  const float minLogit = std::log(minScore / (1 - minScore));
  for (int cy = 0; cy < cells; ++cy)
    for (int cx = 0; cx < cells; ++cx)
      for (int a = 0; a < perCell; ++a) {
        const int i = (cy * cells + cx) * perCell + a;
        if (scores[i] < minLogit) continue;
        // MediaPipe's anchors for this model have a fixed unit size, so the regressors are
        // plain pixel offsets from the cell centre (no exp/variance scaling as in other SSDs).
        const cv::Point2f anchor((cx + 0.5f) * inputSize / cells, (cy + 0.5f) * inputSize / cells);
        const float* r = reg + 16 * i;
        BlazeFaceRaw d;
        d.score = 1.f / (1.f + std::exp(-scores[i]));
        d.centre = anchor + cv::Point2f(r[0], r[1]);
        d.size = cv::Size2f(r[2], r[3]);
        for (int k = 0; k < kBfKeypointCount; ++k) d.keypoints[k] = anchor + cv::Point2f(r[4 + 2 * k], r[5 + 2 * k]);
        out.push_back(d);
      }
}

}  // namespace fc
