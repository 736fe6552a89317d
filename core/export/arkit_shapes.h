#pragma once
// ARKit blendshape weights from the animation parameters δv (12 + 4 eyelid feature points,
// head frame: x right in the image = the subject's left, y down, z away from the camera, IODs).
//
// The mapping. Each shape this rig's points can see has a pattern: the δv it makes on the
// feature points at full strength (arkitPatterns(), numbers in the .cpp, amplitudes from the
// anatomy of the expression they name: e.g. jawOpen drops the lower lip 0.30 IOD and the mouth
// corners 0.12). A frame's weights are the non-negative least-squares fit δv ≈ Σ_s w_s·P_s
// (projected coordinate descent on the small Gram matrix), so shapes that move the same
// point share it by how well each explains the whole face: a jaw drop lowers the corners
// without reading as a frown or stretch, a brow raise is browInnerUp + browOuterUp.
// Weights are then divided by the user's range of motion (calibration: the largest raw
// weight of each shape in a short "make every face" take, after the neutral δv is removed)
// and clamped to [0, 1]. The 52 names are all written (Live Link Face layout); shapes with no
// pattern stay 0. Left/Right are the subject's own sides, as in ARKit.
#include "core/clone/known_expressions.h"

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fc {

constexpr int kArkitShapeCount = 52;

// ARKit's names in Live Link Face's column order (ARFaceAnchor.BlendShapeLocation order as
// Unreal's ELiveLinkFaceBlendShape lists them), lowerCamel as ARKit spells them.
const std::array<const char*, kArkitShapeCount>& arkitShapeNames();
// Index of a name, or -1.
int arkitShapeIndex(const std::string& name);

struct ArkitPattern {
  int shape = -1;      // index in arkitShapeNames()
  FeatureTable dv;     // the δv the shape makes at weight 1 (extended features × 3, IODs)
};
const std::vector<ArkitPattern>& arkitPatterns();

using ArkitWeights = std::array<float, kArkitShapeCount>;

// The per-user range of motion, saved beside the rig (arkitCalibrationPathFor).
struct ArkitCalibration {
  FeatureTable neutral = zeroFeatureTable();   // subtracted from δv before the fit
  std::array<float, kArkitShapeCount> range{};  // raw weight that maps to 1 (0 = uncalibrated: 1)
  // The user's own δv for a shape at weight 1 (guided calibration), replacing the generic
  // pattern in the fit: the tracker's bias on this face is then part of the pattern.
  std::map<int, FeatureTable> patterns;
  int neutralFrames = 0, motionFrames = 0;
};

// Unnormalised fit (weights ≥ 0, not clamped) of one δv, after calibration.neutral is removed.
ArkitWeights arkitRawWeights(const FeatureTable& dv, const ArkitCalibration& calibration = {});
// The fit divided by the range and clamped to [0, 1].
ArkitWeights arkitWeights(const FeatureTable& dv, const ArkitCalibration& calibration = {});

// Neutral: the mean δv of the neutral frames. Range: per shape the largest raw weight over the
// motion frames; shapes the user never made (below minRange) keep range 1 (the patterns'
// own amplitude), and no shape is amplified more than maxGain times, so what reached a shape
// only as cross-talk during the take is not blown up to full weight.
ArkitCalibration calibrateArkit(const std::vector<FeatureTable>& neutralFrames,
                                const std::vector<FeatureTable>& motionFrames, float minRange = 0.2f,
                                float maxGain = 2.0f);

// The expressions a guided range-of-motion take asks for, in the words of core/synth's
// expression field: jaw_open, smile, brow_raise, brow_down, pucker, blink.
const std::vector<std::string>& guidedExpressions();
// Guided calibration: the mean δv of the neutral frames, and for each expression the user made
// on request its δv at full strength (e.g. the mean of its held frames). Each becomes the
// user's pattern of the shapes it drives — the whole face's δv, the tracker's cross-talk on
// other points included — split by side where ARKit has two (smile → the left points for
// mouthSmileLeft, the right ones for mouthSmileRight, the midline shared; brow_down and blink
// the same; brow_raise → each outer brow end for its browOuterUp, the rest for browInnerUp;
// jaw_open → jawOpen; pucker → mouthPucker). Ranges stay 1. Throws std::invalid_argument for
// an expression it does not know.
ArkitCalibration calibrateArkitGuided(const std::vector<FeatureTable>& neutralFrames,
                                      const std::vector<std::pair<std::string, FeatureTable>>& expressionPeaks);

nlohmann::json arkitCalibrationToJson(const ArkitCalibration& c);
ArkitCalibration arkitCalibrationFromJson(const nlohmann::json& j);  // throws std::runtime_error naming the field
// "face.rig.json" → "face.rig.arkit.json": the calibration lives beside the rig it belongs to.
std::filesystem::path arkitCalibrationPathFor(const std::filesystem::path& rigPath);
void writeArkitCalibration(const ArkitCalibration& c, const std::filesystem::path& path);  // atomic
ArkitCalibration readArkitCalibration(const std::filesystem::path& path);

}  // namespace fc
