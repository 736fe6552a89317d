// `facecloner export`: a recorded take (the studio's take file, or `facecloner clone`'s
// anim.json) to the formats other tools import (core/export): glTF 2.0 binary, PC2 point
// cache + rest OBJ, BVH head joint, ARKit-named CSV in Live Link Face's layout; and
// `facecloner export calibrate`: the user's ARKit range of motion from a take, saved beside
// the rig.
#include "app/cli/args.h"
#include "app/cli/command.h"
#include "core/export/arkit_shapes.h"
#include "core/export/take_export.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/rig_io.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"

#include <cmath>
#include <iostream>
#include <sstream>

namespace fc::cli {
namespace {

namespace fs = std::filesystem;

const char* kExportUsage =
    "usage: facecloner export <take.json|anim.json> --format glb|pc2|bvh|arkit-csv -o FILE\n"
    "                         [--rig rig.json] [--arkit-calibration FILE]\n"
    "       facecloner export calibrate <take.json|anim.json> [--rig rig.json] [--neutral-frames N]\n"
    "                         [--sequence jaw_open,smile,brow_raise,brow_down,pucker,blink] [-o FILE]\n\n"
    "Writes a recorded take (the studio's Save Take file, or anim.json of facecloner clone) for\n"
    "other tools, atomically:\n"
    "  glb        glTF 2.0 binary: the rest avatar with its texture, one morph target per moving\n"
    "             part of each rig centre's displacement (their weighted sum is the studio's\n"
    "             deformation), weights + head translation/rotation animated at the take's times\n"
    "  pc2        point cache of the deformed, posed avatar per take frame (Blender's Mesh Cache\n"
    "             modifier), plus the rest mesh as FILE with .obj (same vertex order)\n"
    "  bvh        one Head joint with the head's rotation and position per frame\n"
    "  arkit-csv  the 52 ARKit blendshape weights and head yaw/pitch/roll in Live Link Face's\n"
    "             CSV layout, from dv through the ARKit mapping (docs/export.md)\n"
    "The rig must be the one the take was recorded with (checked by mesh hash and centre\n"
    "count); without --rig the built-in avatar rigged as facecloner clone rigs it.\n"
    "arkit-csv uses the ARKit calibration beside the rig (rig.rig.arkit.json) if there is one,\n"
    "or --arkit-calibration FILE.\n\n"
    "calibrate: the user's range of motion for the ARKit weights. The take is a short 'make every\n"
    "face' recording: the first --neutral-frames (default 10) at rest, then every expression\n"
    "once. Writes the calibration beside the rig (or -o FILE). With --sequence the take is guided:\n"
    "after the neutral frames the listed expressions in that order, in equal parts; each one's\n"
    "held dv becomes the user's own pattern of the ARKit shapes it drives (better on tracked\n"
    "faces: the tracker's bias on this face is then part of the pattern; docs/export.md).\n";

struct Avatar {
  Rig rig;
  AvatarMesh mesh;
  fs::path rigPath;  // empty for the built-in rig
};

Avatar loadAvatar(const Args& a) {
  if (auto rp = a.value("--rig")) {
    Avatar av{readRig(*rp), {}, *rp};
    av.mesh = loadRigMesh(av.rig, *rp);
    return av;
  }
  const fs::path path = builtinAvatarPath();
  Avatar av;
  av.mesh = loadAvatarMesh(path);
  av.rig = makeRig(av.mesh, path.string(), seedCorrespondences(av.mesh.vertexCount(), landmarksPathFor(path)),
                   WidthRule::Constant);
  return av;
}

int runCalibrate(const Args& a) {
  if (a.positional().size() != 2) throw UsageError("calibrate: expected one take");
  const Take take = readTakeFile(a.positional()[1]);
  const int neutral = int(a.number("--neutral-frames", 10));
  if (neutral < 1 || neutral >= int(take.frames.size()))
    throw UsageError("--neutral-frames must be at least 1 and fewer than the take's " +
                     std::to_string(take.frames.size()) + " frames");
  std::vector<FeatureTable> rest, motion;
  for (size_t i = 0; i < take.frames.size(); ++i) (int(i) < neutral ? rest : motion).push_back(take.frames[i].dv);
  ArkitCalibration c;
  if (auto seq = a.value("--sequence")) {
    // Guided: the frames after the neutral ones are the listed expressions, one after the
    // other in equal parts; each one's δv is the mean of its part's frames that move at least
    // 80 % as much as the part's largest (the held expression, not the way in and out).
    std::vector<std::string> names;
    std::stringstream ss(*seq);
    for (std::string n; std::getline(ss, n, ',');)
      if (!n.empty()) names.push_back(n);
    if (names.empty() || motion.size() < names.size() * 3)
      throw UsageError("--sequence: name the expressions, with at least 3 frames each after the neutral ones");
    const FeatureTable base = calibrateArkit(rest, {}).neutral;
    std::vector<std::pair<std::string, FeatureTable>> peaks;
    const size_t per = motion.size() / names.size();
    for (size_t k = 0; k < names.size(); ++k) {
      std::vector<const FeatureTable*> part;
      double largest = 0;
      for (size_t i = k * per; i < (k + 1) * per; ++i) {
        part.push_back(&motion[i]);
        largest = std::max(largest, (motion[i] - base).unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; }).norm());
      }
      FeatureTable sum = zeroFeatureTable();
      int n = 0;
      for (const FeatureTable* f : part) {
        const FeatureTable d = (*f - base).unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
        if (d.norm() >= 0.8 * largest) sum += *f, ++n;
      }
      peaks.emplace_back(names[k], sum / double(std::max(1, n)));
    }
    try {
      c = calibrateArkitGuided(rest, peaks);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  } else {
    c = calibrateArkit(rest, motion);
  }
  fs::path out;
  if (auto o = a.value("-o")) out = *o;
  else if (auto rp = a.value("--rig")) out = arkitCalibrationPathFor(*rp);
  else throw UsageError("give --rig (the calibration is saved beside it) or -o FILE");
  writeArkitCalibration(c, out);
  int calibrated = 0;
  for (float r : c.range) calibrated += r > 0;
  calibrated += int(c.patterns.size());
  std::cout << "calibration: " << neutral << " neutral frames, " << motion.size() << " motion frames, " << calibrated
            << " shapes calibrated (own range or own pattern)\nwritten: " << out.string() << "\n";
  return kExitOk;
}

int runExport(const std::vector<std::string>& argv) {
  Args a(argv, {"--format", "-o", "--rig", "--arkit-calibration", "--neutral-frames", "--sequence"});
  if (!a.positional().empty() && a.positional()[0] == "calibrate") return runCalibrate(a);
  if (a.positional().size() != 1) throw UsageError("expected one take (take.json or anim.json)");
  const auto formatName = a.value("--format");
  if (!formatName) throw UsageError("--format glb|pc2|bvh|arkit-csv is required");
  const auto format = parseExportFormat(*formatName);
  if (!format) throw UsageError("--format must be glb, pc2, bvh or arkit-csv");
  const auto out = a.value("-o");
  if (!out) throw UsageError("-o FILE is required");

  const Take take = readTakeFile(a.positional()[0]);
  const Avatar av = loadAvatar(a);
  ArkitCalibration calibration;
  std::string calibrationName = "none (the patterns' own amplitudes)";
  if (auto c = a.value("--arkit-calibration")) {
    calibration = readArkitCalibration(*c);
    calibrationName = *c;
  } else if (!av.rigPath.empty() && fs::exists(arkitCalibrationPathFor(av.rigPath))) {
    calibration = readArkitCalibration(arkitCalibrationPathFor(av.rigPath));
    calibrationName = arkitCalibrationPathFor(av.rigPath).string();
  }
  const ExportResult r = exportTake(*format, take, av.rig, av.mesh, *out, calibration);
  std::cout << "frames:  " << r.frames << "\n";
  if (*format == ExportFormat::Glb) std::cout << "targets: " << r.morphTargets << "\n";
  if (*format == ExportFormat::ArkitCsv) std::cout << "ARKit calibration: " << calibrationName << "\n";
  std::cout << "written:";
  for (const auto& p : r.written) std::cout << " " << p.string();
  std::cout << "\n";
  return kExitOk;
}

RegisterCommand regExport{{"export", "write a take as glTF (.glb), PC2 + OBJ, BVH or ARKit CSV for other tools",
                           kExportUsage, runExport}};

}  // namespace
}  // namespace fc::cli
