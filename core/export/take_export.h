#pragma once
// One entry point for every take format, shared by `facecloner export` and the studio's
// File ▸ Export Take As…: checks that the take belongs to the rig, then writes the file
// atomically (nothing half-written on any error).
#include "core/export/arkit_shapes.h"
#include "core/export/take.h"
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fc {

enum class ExportFormat { Glb, Pc2, Bvh, ArkitCsv };

const char* exportFormatName(ExportFormat f);        // glb, pc2, bvh, arkit-csv
const char* exportFormatExtension(ExportFormat f);   // .glb, .pc2, .bvh, .csv
std::optional<ExportFormat> parseExportFormat(const std::string& name);
const std::vector<ExportFormat>& exportFormats();

struct ExportResult {
  std::vector<std::filesystem::path> written;  // the file, and for PC2 the rest OBJ beside it
  int frames = 0;
  int morphTargets = 0;  // glb only
};

// PC2 also writes the rest mesh as "<path without extension>.obj". Throws std::runtime_error
// (take and rig do not match, empty take) or AtomicWriteError (unwritable path).
ExportResult exportTake(ExportFormat format, const Take& take, const Rig& rig, const AvatarMesh& mesh,
                        const std::filesystem::path& path, const ArkitCalibration& calibration = {});

}  // namespace fc
