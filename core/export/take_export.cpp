#include "core/export/take_export.h"

#include "core/clone/retargeter.h"
#include "core/export/glb_writer.h"
#include "core/export/live_link_csv.h"
#include "core/export/morph_targets.h"
#include "core/export/motion_capture.h"
#include "core/export/point_cache.h"
#include "core/features/feature_points.h"

#include <stdexcept>

namespace fc {

const char* exportFormatName(ExportFormat f) {
  switch (f) {
    case ExportFormat::Glb: return "glb";
    case ExportFormat::Pc2: return "pc2";
    case ExportFormat::Bvh: return "bvh";
    case ExportFormat::ArkitCsv: return "arkit-csv";
  }
  return "?";
}

const char* exportFormatExtension(ExportFormat f) {
  switch (f) {
    case ExportFormat::Glb: return ".glb";
    case ExportFormat::Pc2: return ".pc2";
    case ExportFormat::Bvh: return ".bvh";
    case ExportFormat::ArkitCsv: return ".csv";
  }
  return "";
}

const std::vector<ExportFormat>& exportFormats() {
  static const std::vector<ExportFormat> f = {ExportFormat::Glb, ExportFormat::Pc2, ExportFormat::Bvh, ExportFormat::ArkitCsv};
  return f;
}

std::optional<ExportFormat> parseExportFormat(const std::string& name) {
  for (ExportFormat f : exportFormats())
    if (name == exportFormatName(f)) return f;
  return std::nullopt;
}

ExportResult exportTake(ExportFormat format, const Take& take, const Rig& rig, const AvatarMesh& mesh,
                        const std::filesystem::path& path, const ArkitCalibration& calibration) {
  if (mesh.vertexCount() != rig.mesh.vertexCount)
    throw std::runtime_error("the mesh has " + std::to_string(mesh.vertexCount()) + " vertices, the rig was made for " +
                             std::to_string(rig.mesh.vertexCount));
  checkTakeMatchesRig(take, rig.mesh.hash, rig.featureCount());
  ExportResult r;
  r.frames = int(take.frames.size());
  if (format == ExportFormat::ArkitCsv) {  // needs δv only, no deformation
    writeTakeLiveLinkCsv(take, calibration, path);
    r.written.push_back(path);
    return r;
  }
  const Retargeter retargeter(rig, mesh);
  switch (format) {
    case ExportFormat::Glb: {
      std::vector<std::string> names;
      const auto& defs = extendedFeaturePoints();
      for (const auto& c : rig.correspondences)
        names.push_back(c.feature >= 0 && c.feature < int(defs.size()) ? defs[size_t(c.feature)].name
                                                                         : "centre" + std::to_string(names.size()));
      writeTakeGlb(take, mesh, retargeter.deformer(), names, path);
      r.morphTargets = int(morphTargetsFor(take, names).targets.size());
      r.written.push_back(path);
      break;
    }
    case ExportFormat::Pc2: {
      std::filesystem::path obj = path;
      obj.replace_extension(".obj");
      writeTakePc2(take, retargeter.deformer(), path);
      writeRestObj(mesh, obj);
      r.written = {path, obj};
      break;
    }
    case ExportFormat::Bvh:
      writeTakeBvh(take, retargeter.restCentre(), retargeter.interOcular(), path);
      r.written.push_back(path);
      break;
    case ExportFormat::ArkitCsv: break;
  }
  return r;
}

}  // namespace fc
