// Writes the seeds of fuzz_glb and fuzz_pc2 into corpus/: real exports (fc::exportTake, the
// code behind `facecloner export` and the studio's Export Take As…) of short takes on the
// octahedron of the other seeds, small enough for the fuzzers' input length. Usage:
// `fuzz_make_export_seeds <tests/fuzz/corpus>`.
#include "core/export/take_export.h"
#include "core/rig/update_rig.h"
#include "tests/fuzz/octahedron.h"

#include <opencv2/imgcodecs.hpp>

#include <unistd.h>

#include <cmath>
#include <iostream>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_export_seeds <tests/fuzz/corpus>\n";
    return 2;
  }
  const fs::path dir = argv[1];
  auto mesh = fc::fuzz::octahedron();
  // The outer eye corners (3.12, 3.7: the exporter's inter-ocular distance), a mouth corner
  // and the upper lip, on four of the six vertices.
  const std::vector<fc::Correspondence> corr{{4, 0}, {7, 1}, {8, 4}, {9, 2}};
  const fc::Rig rig = fc::makeRig(mesh, "octahedron.obj", corr, fc::WidthRule::Constant);
  fs::create_directories(dir / "fuzz_glb");
  fs::create_directories(dir / "fuzz_pc2");
  const fs::path scratch = fs::temp_directory_path() / ("fc_export_seeds_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  // A 4×4 PNG texture for one of them: the .glb then embeds an image (tinygltf decodes it).
  const fs::path texture = scratch / "octahedron.png";
  cv::Mat pixels(4, 4, CV_8UC3);
  for (int i = 0; i < 16; ++i) pixels.at<cv::Vec3b>(i / 4, i % 4) = cv::Vec3b(uchar(16 * i), uchar(255 - 16 * i), 128);
  cv::imwrite(texture.string(), pixels);
  int written = 0;
  for (int frames : {1, 3, 8}) {
    mesh.texturePath = frames == 3 ? texture : fs::path();
    fc::Take take;
    take.meshHash = rig.mesh.hash;
    take.featureCount = rig.featureCount();
    for (int i = 0; i < frames; ++i) {
      fc::TakeFrame f;
      f.timeSec = i / 30.0;
      f.status = "tracked";
      f.displacements = fc::FeatureDisplacementsF::Zero(rig.featureCount(), 3);
      for (int k = 0; k < rig.featureCount(); ++k) f.displacements(k, k % 3) = 0.05f * float(std::sin(0.9 * i + k));
      f.avatarTransform = Eigen::Translation3d(0.01 * i, 0, 0) * Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitY());
      take.frames.push_back(f);
    }
    const std::string name = "octahedron_" + std::to_string(frames) + "_frames";
    for (auto [format, sub] : {std::pair{fc::ExportFormat::Glb, "fuzz_glb"}, std::pair{fc::ExportFormat::Pc2, "fuzz_pc2"}}) {
      const bool textured = format == fc::ExportFormat::Glb && !mesh.texturePath.empty();
      const fs::path out = scratch / (name + (textured ? "_textured" : "") + fc::exportFormatExtension(format));
      fc::exportTake(format, take, rig, mesh, out);
      fs::copy_file(out, dir / sub / out.filename(), fs::copy_options::overwrite_existing);
      ++written;
    }
  }
  fs::remove_all(scratch);
  std::cout << written << " seeds written\n";
  return 0;
}
