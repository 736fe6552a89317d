#include "core/autorig/auto_place.h"

#include "core/autorig/surface_pick.h"
#include "core/detect/cnn_landmarks.h"
#include "core/detect/face_detector.h"
#include "core/features/feature_points.h"
#include "core/synth/raster_synthetic_renderer.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace fc {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The detection nearest the image centre among the confident ones: the views are centred on
// the face, and a render holds one head (a second box is a false one on the neck or ear).
const FaceCandidate* centralFace(const std::vector<FaceCandidate>& faces, const cv::Size& size) {
  const FaceCandidate* best = nullptr;
  double bestD = 0;
  const cv::Point2f centre(0.5f * float(size.width), 0.5f * float(size.height));
  for (const FaceCandidate& f : faces) {
    const double d = cv::norm((f.box.tl() + f.box.br()) * 0.5f - centre);
    if (!best || d < bestD) best = &f, bestD = d;
  }
  return best;
}

struct Stepper {
  const AutoPlaceProgress& progress;
  int total = 1, done = 0;
  void step(const std::string& stage) {
    ++done;
    if (progress && !progress(std::min(1.0, double(done) / double(total)), stage)) throw AutoPlaceCancelled();
  }
};

// A camera distance at which the whole rest mesh fits the image in any axis view.
double overviewDistance(const SyntheticHead& head, const PinholeCamera& cam) {
  const double extent = head.extentMm().maxCoeff();
  return 0.5 * extent + cam.fy * extent / (0.85 * double(cam.height));
}

// One view as the combination and the refinement see it.
struct ViewData {
  const PlacementView& view;
  SurfacePicker picker;
  Positions camera;                  // every vertex, camera frame
  std::vector<cv::Point2f> points;   // the network's points after the offsets
  double eye = 0;                    // eye distance in the image, pixels
  ViewData(const SyntheticHead& head, const PlacementView& v)
      : view(v), picker(head, v.pose, v.camera), camera(head.cameraVertices(nullptr, v.pose)),
        eye(cv::norm(v.points[kLeftEyeOuter] - v.points[kRightEyeOuter])) {}
};

// A point on the surface: barycentric weights on a triangle's corners (a vertex: one weight 1).
struct SurfaceSample {
  int v[3] = {0, 0, 0};
  double w[3] = {1, 0, 0};
  Eigen::Vector3d in(const Positions& p) const {
    return w[0] * p.row(v[0]).transpose() + w[1] * p.row(v[1]).transpose() + w[2] * p.row(v[2]).transpose();
  }
};

// The refinement (ReprojectionOptions): the surface point near p.surface whose projections best
// match the views' points, among those the frontmost view sees. The candidates are the vertices and,
// where fewer than denseVertices vertices are near, the triangles' centres and edge midpoints, so a
// coarse mesh is searched finer than its vertices before the snap.
void refineByReprojection(const Positions& rest, const Triangles& tris, const std::vector<ViewData>& vd, int f,
                          double iod, const ReprojectionOptions& o, PlacedPoint& p) {
  if (vd.empty() || !(iod > 0)) return;
  const double r2 = std::pow(o.radiusIod * iod, 2);
  const double s2 = o.scaleEye * o.scaleEye;
  std::vector<char> near(size_t(rest.rows()), 0);
  std::vector<SurfaceSample> cand;
  for (Eigen::Index i = 0; i < rest.rows(); ++i)
    if ((rest.row(i).transpose() - p.surface).squaredNorm() <= r2) {
      near[size_t(i)] = 1;
      SurfaceSample c;
      c.v[0] = c.v[1] = c.v[2] = int(i);
      cand.push_back(c);
    }
  // A dense mesh is searched at its vertices only (the cost stays ≈ linear in the mesh).
  const bool coarse = cand.size() < size_t(o.denseVertices);
  for (Eigen::Index t = 0; coarse && t < tris.rows(); ++t) {
    const int a = tris(t, 0), b = tris(t, 1), c = tris(t, 2);
    if (!near[size_t(a)] && !near[size_t(b)] && !near[size_t(c)]) continue;
    cand.push_back({{a, b, c}, {1.0 / 3, 1.0 / 3, 1.0 / 3}});
    cand.push_back({{a, b, c}, {0.5, 0.5, 0}});
    cand.push_back({{a, b, c}, {0, 0.5, 0.5}});
    cand.push_back({{a, b, c}, {0.5, 0, 0.5}});
  }
  if (cand.empty()) return;
  auto residuals = [&](const SurfaceSample& c, const ViewData& d) {
    const Eigen::Vector2d x = d.view.camera.project(c.in(d.camera));
    const double dx = x.x() - double(d.points[size_t(f)].x), dy = x.y() - double(d.points[size_t(f)].y);
    return (dx * dx + dy * dy) / (d.eye * d.eye);
  };
  std::vector<std::pair<double, size_t>> cost;
  cost.reserve(cand.size());
  for (size_t k = 0; k < cand.size(); ++k) {
    double c = 0;
    for (const ViewData& d : vd) c += double(d.view.confidence[size_t(f)]) * std::log1p(residuals(cand[k], d) / s2);
    cost.emplace_back(c, k);
  }
  std::sort(cost.begin(), cost.end());
  // The frontmost view: the least turned.
  const ViewData* front = &vd.front();
  for (const ViewData& d : vd)
    if (std::hypot(d.view.turn.yaw, d.view.turn.pitch) < std::hypot(front->view.turn.yaw, front->view.turn.pitch)) front = &d;
  const int tries = std::min<int>(o.maxVisibilityChecks, int(cost.size()));
  for (int k = 0; k < tries; ++k) {
    const SurfaceSample& c = cand[cost[size_t(k)].second];
    const Eigen::Vector2d x = front->view.camera.project(c.in(front->camera));
    const auto hit = front->picker.pick(x.x(), x.y());
    const Eigen::Vector3d m = c.in(rest);
    if (!hit || (hit->mesh - m).norm() > 0.02 * iod) continue;  // hidden from the front
    p.surface = m;
    double ss = 0;
    for (const ViewData& d : vd) ss += residuals(c, d);
    p.reprojectionEye = std::sqrt(ss / double(vd.size()));
    return;
  }
}

}  // namespace

std::vector<Correspondence> AutoPlacement::correspondences() const {
  std::vector<Correspondence> c;
  for (const PlacedPoint& p : points)
    if (p.vertex >= 0) c.push_back({p.feature, p.vertex});
  return c;
}

int AutoPlacement::assignedCount() const {
  return int(std::count_if(points.begin(), points.end(), [](const PlacedPoint& p) { return p.vertex >= 0; }));
}

cv::Point2f offsetPoint(const PlacementView& v, int feature, const Eigen::Vector2d& o) {
  const cv::Point2f a = v.points[kRightEyeOuter], b = v.points[kLeftEyeOuter];
  const cv::Point2f ex = b - a;                 // eye line, length = the eye distance in pixels
  const cv::Point2f ey(-ex.y, ex.x);            // perpendicular, toward the chin (y down)
  return v.points[size_t(feature)] + float(o.x()) * ex + float(o.y()) * ey;
}

Eigen::Vector2d offsetTo(const PlacementView& v, int feature, const cv::Point2f& target) {
  const cv::Point2f a = v.points[kRightEyeOuter], b = v.points[kLeftEyeOuter];
  const cv::Point2f ex = b - a, ey(-ex.y, ex.x);
  const cv::Point2f d = target - v.points[size_t(feature)];
  const double l2 = double(ex.dot(ex));
  return l2 > 0 ? Eigen::Vector2d(double(d.dot(ex)) / l2, double(d.dot(ey)) / l2) : Eigen::Vector2d::Zero();
}

PlacementViews renderPlacementViews(const AvatarMesh& mesh, const AutoPlaceOptions& opt, const AutoPlaceProgress& progress) {
  if (mesh.vertexCount() == 0 || mesh.faceCount() == 0)
    throw std::invalid_argument("auto-placement needs a mesh with vertices and triangles");
  const bool searchFacing = opt.findFacing && !opt.orientation;
  Stepper stepper{progress, (searchFacing ? int(axisOrientations().size()) : 0) + 1 + int(opt.views.size()) + 1};

  RasterSyntheticRenderer renderer(mesh);
  const SyntheticHead& head = renderer.head();
  const std::unique_ptr<FaceDetector> detector = makeFaceDetector();
  PlacementViews out;

  // 1. Facing: the axis view where the detector is most sure of a face. An open face mesh seen
  //    from behind shows its hollow inside, which the detector takes for a face too (the
  //    hollow-face illusion): a view whose surface under the face's centre turns its back to the
  //    camera counts a quarter.
  SceneOptions small;
  small.camera = PinholeCamera::forImage(opt.facingImageSize, opt.facingImageSize);
  MeshOrientation orientation = opt.orientation.value_or(axisOrientations().front());
  if (searchFacing) {
    const double dist = overviewDistance(head, small.camera);
    double bestScore = -1;
    for (const MeshOrientation& o : axisOrientations()) {
      HeadPose pose;
      pose.rotation = Eigen::Quaterniond(o.frontalRotation());
      pose.translation = Eigen::Vector3d(0, 0, dist);
      const cv::Mat img = renderer.render(nullptr, pose, small);
      const auto faces = detector->detect(img);
      double score = 0;
      if (const FaceCandidate* face = centralFace(faces, img.size())) {
        score = double(face->score);
        const cv::Point2f c = (face->box.tl() + face->box.br()) * 0.5f;
        const auto hit = SurfacePicker(head, pose, small.camera).pick(c.x, c.y);
        if (hit && !hit->frontFacing) score *= 0.25;
      }
      out.facingScores.emplace_back(o.facingName(), score);
      if (score > bestScore) bestScore = score, orientation = o;
      stepper.step("facing " + o.facingName());
    }
    out.facingScore = bestScore;
    if (!(bestScore > 0)) {
      out.orientation = orientation;
      out.error = "no face found in any of the six axis views";
      return out;
    }
  }

  // 2. Framing: pivot on the surface at the face's centre, the distance that gives the face
  //    its share of the image, and the roll that levels the eyes.
  SceneOptions scene;
  scene.camera = PinholeCamera::forImage(opt.imageSize, opt.imageSize);
  const PinholeCamera& cam = scene.camera;
  Eigen::Vector3d pivotHead = Eigen::Vector3d::Zero();  // head frame
  double distance = overviewDistance(head, cam);
  {
    HeadPose pose;
    pose.rotation = Eigen::Quaterniond(orientation.frontalRotation());
    pose.translation = Eigen::Vector3d(0, 0, distance);
    const cv::Mat img = renderer.render(nullptr, pose, scene);
    const auto faces = detector->detect(img);
    const FaceCandidate* face = centralFace(faces, img.size());
    if (!face) {
      out.orientation = orientation;
      out.error = "no face found in the " + orientation.facingName() + " view";
      return out;
    }
    if (!searchFacing) out.facingScore = face->score;
    orientation.rollDeg -= eyeLineRoll(*face) / kDeg;  // image angle of the eye line (y down)
    const cv::Point2f c = (face->box.tl() + face->box.br()) * 0.5f;
    double depth = distance;
    if (const auto hit = SurfacePicker(head, pose, cam).pick(c.x, c.y)) {
      pivotHead = pose.inverse().apply(hit->camera);
      depth = hit->depth;
    }
    // Image size of the face ∝ 1 / its depth: move the camera so the box gets faceFraction.
    const double want = opt.faceFraction * double(cam.height);
    distance = depth * double(face->box.height) / want;
    stepper.step("framing");
  }
  out.orientation = orientation;

  // 3. Views: the network's points in each render.
  const int featureCount = opt.eyelids ? int(extendedFeaturePoints().size()) : kMajorFeatureCount;
  const Eigen::Matrix3d front = orientation.frontalRotation();
  for (size_t v = 0; v < opt.views.size(); ++v) {
    PlacementView view;
    view.turn = opt.views[v];
    view.camera = cam;
    const Eigen::Matrix3d r = HeadPose::fromEuler(opt.views[v]).R() * front;
    view.pose.rotation = Eigen::Quaterniond(r);
    view.pose.translation = Eigen::Vector3d(0, 0, distance) - r * pivotHead;
    const cv::Mat img = renderer.render(nullptr, view.pose, scene);
    const auto faces = detector->detect(img);
    if (const FaceCandidate* face = centralFace(faces, img.size())) {
      const auto fp = cnnFeaturePoints(img, *face);
      if (!fp) throw DetectError("the 68-point landmark network's model is missing (resources/detect)");
      view.faceFound = true;
      view.points.assign(fp->points.begin(), fp->points.begin() + featureCount);
      view.confidence.assign(fp->confidence.begin(), fp->confidence.begin() + featureCount);
    }
    out.views.push_back(std::move(view));
    stepper.step("view " + std::to_string(v + 1));
  }
  return out;
}

AutoPlacement placeFromViews(const AvatarMesh& mesh, const PlacementViews& pv, const AutoPlaceOptions& opt) {
  const int featureCount = opt.eyelids ? int(extendedFeaturePoints().size()) : kMajorFeatureCount;
  AutoPlacement out;
  out.orientation = pv.orientation;
  out.facingScore = pv.facingScore;
  out.facingScores = pv.facingScores;
  out.error = pv.error;
  for (int f = 0; f < featureCount; ++f) {
    PlacedPoint p;
    p.feature = f;
    p.reason = pv.error.empty() ? "no view found it" : pv.error;
    out.points.push_back(p);
  }
  if (!pv.error.empty()) return out;
  const std::vector<PointOffset>& offsets =
      !opt.pointOffsets.empty() ? opt.pointOffsets : opt.useDefaultOffsets ? autoPlacePointOffsets() : opt.pointOffsets;

  const SyntheticHead head(mesh);
  std::vector<std::vector<PointObservation>> obs(static_cast<size_t>(featureCount));
  std::vector<double> iods;
  std::vector<ViewData> vd;
  vd.reserve(pv.views.size());
  for (size_t v = 0; v < pv.views.size(); ++v) {
    const PlacementView& view = pv.views[v];
    if (!view.faceFound || int(view.points.size()) < featureCount) continue;
    ++out.viewsWithFace;
    vd.emplace_back(head, view);
    ViewData& d = vd.back();
    std::vector<std::optional<SurfaceHit>> hits(static_cast<size_t>(featureCount));
    for (int f = 0; f < featureCount; ++f) {
      const cv::Point2f p = size_t(f) < offsets.size() ? offsetPoint(view, f, offsets[size_t(f)].at(view.turn)) : view.points[size_t(f)];
      d.points.push_back(p);
      hits[size_t(f)] = d.picker.pick(p.x, p.y);
      if (hits[size_t(f)]) obs[size_t(f)].push_back({hits[size_t(f)]->mesh, double(view.confidence[size_t(f)]), int(v)});
    }
    if (hits[kRightEyeOuter] && hits[kLeftEyeOuter])
      iods.push_back((hits[kRightEyeOuter]->mesh - hits[kLeftEyeOuter]->mesh).norm());
  }
  if (!iods.empty()) {
    std::nth_element(iods.begin(), iods.begin() + long(iods.size() / 2), iods.end());
    out.iod = iods[iods.size() / 2];
  }
  if (out.viewsWithFace == 0) {
    out.error = "the face was not found in any of the views";
    for (auto& p : out.points) p.reason = out.error;
    return out;
  }

  // 4. Combine, snap to a vertex, one vertex per point (the more confident point keeps it).
  const Positions rest = mesh.positions();
  std::vector<CombinedPoint> combined(static_cast<size_t>(featureCount));
  std::vector<int> order;
  for (int f = 0; f < featureCount; ++f) {
    combined[size_t(f)] = combineViews(obs[size_t(f)], out.iod, int(pv.views.size()), opt.combine);
    PlacedPoint& p = out.points[size_t(f)];
    p.views = combined[size_t(f)].inliers;
    p.spreadIod = combined[size_t(f)].spreadIod;
    p.surface = combined[size_t(f)].mesh;
    p.reason = combined[size_t(f)].reason;
    if (combined[size_t(f)].assigned) {
      order.push_back(f);
      if (opt.reprojection.enabled && (!opt.reprojection.onlyOutvoted || combined[size_t(f)].inliers < combined[size_t(f)].observations))
        refineByReprojection(rest, head.triangles(), vd, f, out.iod, opt.reprojection, p);
    }
  }
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return combined[size_t(a)].confidence > combined[size_t(b)].confidence; });
  std::vector<bool> taken(static_cast<size_t>(rest.rows()), false);
  for (int f : order) {
    PlacedPoint& p = out.points[size_t(f)];
    const Eigen::VectorXd d2 = (rest.rowwise() - p.surface.transpose()).rowwise().squaredNorm();
    int best = -1;
    for (Eigen::Index i = 0; i < d2.size(); ++i)
      if (!taken[size_t(i)] && (best < 0 || d2(i) < d2(best))) best = int(i);
    // A snap further than the views' own tolerance: the mesh is too coarse there.
    if (best < 0 || std::sqrt(d2(best)) > opt.combine.inlierIod * out.iod) {
      p.reason = "no free vertex near the point";
      continue;
    }
    taken[size_t(best)] = true;
    p.vertex = best;
    p.confidence = combined[size_t(f)].confidence;
    p.lowConfidence = p.confidence < opt.lowConfidence;
    p.reason.clear();
  }
  return out;
}

AutoPlacement autoPlaceCorrespondences(const AvatarMesh& mesh, const AutoPlaceOptions& opt,
                                       const AutoPlaceProgress& progress) {
  const PlacementViews views = renderPlacementViews(mesh, opt, progress);
  AutoPlacement a = placeFromViews(mesh, views, opt);
  if (progress && !progress(1.0, "combining")) throw AutoPlaceCancelled();
  return a;
}

}  // namespace fc
