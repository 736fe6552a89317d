#include "core/synth/face_variation.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fc {
namespace {

// MediaPipe FaceMesh landmark indices (resources/avatars/astronaut_face/landmarks.json).
constexpr int kVertexCount = 468;
constexpr int kEyeOuterR = 33, kEyeInnerR = 133, kEyeInnerL = 362, kEyeOuterL = 263;
constexpr int kNoseTip = 1, kMouthR = 61, kMouthL = 291, kChin = 152;

bool isFaceMesh(const Positions& p) { return p.rows() == kVertexCount; }

// Nose length: the nose's protrusion in front of its own base, scaled. Weight falls off
// with the distance from the tip in the face plane (σ = 0.3 IOD: the nose, not the cheeks);
// the base depth is the weighted surface's depth 0.45 IOD from the tip.
void scaleNose(Positions& p, double factor) {
  const double iod = (p.row(kEyeOuterR) - p.row(kEyeOuterL)).norm();
  const Eigen::RowVector3d tip = p.row(kNoseTip);
  const double sigma = 0.3 * iod;
  double baseSum = 0, baseW = 0;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    const double r = std::hypot(p(i, 0) - tip.x(), p(i, 1) - tip.y());
    const double w = std::exp(-std::pow((r - 0.45 * iod) / (0.08 * iod), 2));
    baseSum += w * p(i, 2), baseW += w;
  }
  const double base = baseW > 0 ? baseSum / baseW : tip.z() - 0.3 * iod;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    const double r = std::hypot(p(i, 0) - tip.x(), p(i, 1) - tip.y());
    const double w = std::exp(-0.5 * (r / sigma) * (r / sigma));
    p(i, 2) += (factor - 1) * w * std::max(0.0, p(i, 2) - base);
  }
}

// Jaw width: below the mouth corners, x is scaled about the face's midline by a factor that
// grows from 1 at the mouth to `factor` at the chin's height.
void scaleJaw(Positions& p, double factor) {
  const double mouthY = 0.5 * (p(kMouthR, 1) + p(kMouthL, 1));
  const double chinY = p(kChin, 1);
  const double midX = 0.5 * (p(kEyeOuterR, 0) + p(kEyeOuterL, 0));
  if (mouthY - chinY <= 0) return;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    const double t = std::clamp((mouthY - p(i, 1)) / (mouthY - chinY), 0.0, 1.0);
    const double s = 1 + (factor - 1) * t * t * (3 - 2 * t);
    p(i, 0) = midX + s * (p(i, 0) - midX);
  }
}

// Glasses: two dark rims and a bridge, painted in texture space around each eye's corners.
void paintGlasses(cv::Mat& tex, const AvatarMesh& face) {
  auto uvOf = [&](int v) {
    const auto t = face.mesh.texcoord2D(OpenMesh::VertexHandle(v));
    return cv::Point2d(t[0] * tex.cols, (1 - t[1]) * tex.rows);
  };
  const cv::Point2d eyeR = 0.5 * (uvOf(kEyeOuterR) + uvOf(kEyeInnerR));
  const cv::Point2d eyeL = 0.5 * (uvOf(kEyeOuterL) + uvOf(kEyeInnerL));
  const double eyeW = 0.5 * (cv::norm(uvOf(kEyeOuterR) - uvOf(kEyeInnerR)) + cv::norm(uvOf(kEyeOuterL) - uvOf(kEyeInnerL)));
  const double angle = std::atan2(eyeL.y - eyeR.y, eyeL.x - eyeR.x) * 180 / M_PI;
  const int thick = std::max(2, int(std::lround(0.12 * eyeW)));
  const cv::Size axes(int(std::lround(0.75 * eyeW)), int(std::lround(0.5 * eyeW)));
  const cv::Scalar frame(25, 22, 20);
  for (const cv::Point2d& c : {eyeR, eyeL}) cv::ellipse(tex, cv::Point(c), axes, angle, 0, 360, frame, thick, cv::LINE_AA);
  const cv::Point2d dir = (eyeL - eyeR) / std::max(1e-9, cv::norm(eyeL - eyeR));
  cv::line(tex, cv::Point(eyeR + dir * axes.width), cv::Point(eyeL - dir * axes.width), frame, thick, cv::LINE_AA);
}

}  // namespace

const std::vector<FaceVariation>& standardFaceVariations() {
  static const std::vector<FaceVariation> v = [] {
    std::vector<FaceVariation> out;
    auto add = [&](const char* name, auto edit) {
      FaceVariation f;
      f.name = name;
      edit(f);
      out.push_back(f);
    };
    add("none", [](FaceVariation&) {});
    add("wide", [](FaceVariation& f) { f.width = 1.15; });
    add("narrow", [](FaceVariation& f) { f.width = 0.85; });
    add("deep", [](FaceVariation& f) { f.depth = 1.15; });
    add("flat", [](FaceVariation& f) { f.depth = 0.85; });
    add("long_nose", [](FaceVariation& f) { f.noseLength = 1.15; });
    add("short_nose", [](FaceVariation& f) { f.noseLength = 0.85; });
    add("wide_jaw", [](FaceVariation& f) { f.jawWidth = 1.15; });
    add("narrow_jaw", [](FaceVariation& f) { f.jawWidth = 0.85; });
    add("dark_skin", [](FaceVariation& f) { f.skinTone = -1; });
    add("light_skin", [](FaceVariation& f) { f.skinTone = 0.5; });
    add("glasses", [](FaceVariation& f) { f.glasses = true; });
    return out;
  }();
  return v;
}

const FaceVariation& faceVariation(const std::string& name) {
  for (const auto& v : standardFaceVariations())
    if (v.name == name) return v;
  throw std::invalid_argument("unknown face variation '" + name + "'");
}

AvatarMesh applyFaceVariation(const AvatarMesh& face, const FaceVariation& v, const std::filesystem::path& workDir) {
  AvatarMesh out = face;
  Positions p = face.positions();
  if ((v.noseLength != 1 || v.jawWidth != 1) && !isFaceMesh(p))
    throw std::invalid_argument("face variation '" + v.name + "' needs a 468-vertex MediaPipe FaceMesh mesh");
  const Eigen::RowVector3d c = p.colwise().mean();
  if (v.width != 1) p.col(0) = (p.col(0).array() - c.x()) * v.width + c.x();
  if (v.depth != 1) p.col(2) = (p.col(2).array() - c.z()) * v.depth + c.z();
  if (v.noseLength != 1) scaleNose(p, v.noseLength);
  if (v.jawWidth != 1) scaleJaw(p, v.jawWidth);
  out.setPositions(p);

  if ((v.skinTone != 0 || v.glasses) && !face.texturePath.empty()) {
    cv::Mat tex = cv::imread(face.texturePath.string(), cv::IMREAD_COLOR);
    if (tex.empty()) throw std::runtime_error("cannot read texture " + face.texturePath.string());
    if (v.skinTone != 0) {
      // Brightness and a little more red-brown when darker (melanin absorbs blue most).
      const double k = 1 + 0.45 * v.skinTone;
      const cv::Scalar gain = v.skinTone < 0 ? cv::Scalar(k * 0.85, k * 0.95, k) : cv::Scalar(k, k, k);
      cv::Mat f;
      tex.convertTo(f, CV_32FC3);
      cv::multiply(f, gain, f);
      f.convertTo(tex, CV_8UC3);
    }
    if (v.glasses) paintGlasses(tex, face);
    std::filesystem::create_directories(workDir);
    const auto file = workDir / (face.sourcePath.stem().string() + "_" + v.name + ".png");
    if (!cv::imwrite(file.string(), tex)) throw std::runtime_error("cannot write " + file.string());
    out.texturePath = file;
  }
  return out;
}

}  // namespace fc
