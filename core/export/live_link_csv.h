#pragma once
// A take as ARKit blendshape curves in the column layout of Live Link Face's CSV recordings
// (what the Blender, Maya and MotionBuilder importers of those files read, and MetaHuman
// pipelines take): Timecode, BlendShapeCount (61), the 52 ARKit names capitalised
// (EyeBlinkLeft, …, TongueOut) in Live Link Face's order, HeadYaw, HeadPitch, HeadRoll, then
// the two eyes' yaw/pitch/roll (0: this tracker does not see gaze). Timecode is
// HH:MM:SS:FF.mmm at the take's rounded frame rate, from 00:00:00:00. Weights come from δv
// through arkit_shapes.h (with the user's calibration when given); head angles are core/pose's
// yaw/pitch/roll of the head relative to the take's first frame, in radians.
#include "core/export/arkit_shapes.h"
#include "core/export/take.h"

#include <filesystem>
#include <string>

namespace fc {

std::string liveLinkCsvHeader();
std::string takeLiveLinkCsv(const Take& take, const ArkitCalibration& calibration);
void writeTakeLiveLinkCsv(const Take& take, const ArkitCalibration& calibration, const std::filesystem::path& path);

}  // namespace fc
