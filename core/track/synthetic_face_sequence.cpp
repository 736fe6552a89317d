#include "core/track/synthetic_face_sequence.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fc {

ProjectedFace makeProjectedFace(const AvatarMesh& mesh, double rotationCentreDepthMm) {
  ProjectedFace f;
  f.texture = cv::imread(mesh.texturePath.string(), cv::IMREAD_COLOR);
  if (f.texture.empty()) throw std::runtime_error("projected face: cannot read texture " + mesh.texturePath.string());
  const Positions p = mesh.positions();
  for (int i = 0; i < p.rows(); ++i) {
    // Mesh frame (+Y up, face toward +Z) → head frame (camera axes: y down, z away from the
    // camera), origin moved back to the centre of rotation.
    f.vertices.emplace_back(p(i, 0), -p(i, 1), -p(i, 2) + rotationCentreDepthMm);
    const auto vh = mesh.mesh.vertex_handle(i);
    const auto t = mesh.mesh.texcoord2D(vh);
    f.uv.emplace_back(t[0] * f.texture.cols, (1 - t[1]) * f.texture.rows);  // OBJ v is bottom-up
  }
  Eigen::Vector3d meanNormal = Eigen::Vector3d::Zero();
  for (const auto fh : mesh.mesh.faces()) {
    cv::Vec3i tri;
    int k = 0;
    for (const auto vh : mesh.mesh.fv_range(fh)) tri[k++] = vh.idx();
    f.triangles.push_back(tri);
    const Eigen::Vector3d &a = f.vertices[tri[0]], &b = f.vertices[tri[1]], &c = f.vertices[tri[2]];
    meanNormal += (b - a).cross(c - a);
  }
  // The face looks toward the camera (head −z): make every triangle's normal agree.
  if (meanNormal.z() > 0)
    for (auto& t : f.triangles) std::swap(t[1], t[2]);
  return f;
}

ProjectedFace makeProjectedCylinder(const cv::Mat& texture, double r, double h, double thetaMaxDeg) {
  ProjectedFace f;
  f.texture = texture;
  const int nt = 40, ny = 30;
  const double tmax = thetaMaxDeg * M_PI / 180;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nt; ++i) {
      const double a = double(i) / nt, b = double(j) / ny;
      const double theta = -tmax + 2 * tmax * a;
      f.vertices.emplace_back(r * std::sin(theta), -h + 2 * h * b, -r * std::cos(theta));
      f.uv.emplace_back(float(a * (texture.cols - 1)), float(b * (texture.rows - 1)));
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nt; ++i) {
      const int v00 = j * (nt + 1) + i, v01 = v00 + 1, v10 = v00 + nt + 1, v11 = v10 + 1;
      // Wound so (b−a)×(c−a) points outward (−z at theta = 0).
      f.triangles.emplace_back(v00, v10, v01);
      f.triangles.emplace_back(v01, v10, v11);
    }
  return f;
}

cv::Rect faceBoxAt(const ProjectedFace& face, const HeadPose& pose, const PinholeCamera& cam) {
  std::vector<cv::Point2f> pts;
  for (const auto& v : face.vertices) {
    const Eigen::Vector2d u = cam.project(pose.apply(v));
    pts.emplace_back(float(u.x()), float(u.y()));
  }
  return cv::boundingRect(pts);
}

void drawProjectedFace(const ProjectedFace& face, const HeadPose& pose, const PinholeCamera& cam, cv::Mat& frame) {
  std::vector<Eigen::Vector3d> X(face.vertices.size());
  std::vector<cv::Point2f> px(face.vertices.size());
  for (size_t i = 0; i < X.size(); ++i) {
    X[i] = pose.apply(face.vertices[i]);
    const Eigen::Vector2d u = cam.project(X[i]);
    px[i] = {float(u.x()), float(u.y())};
  }
  // Painter's algorithm: visible triangles sorted far to near.
  std::vector<std::pair<double, int>> order;
  for (size_t t = 0; t < face.triangles.size(); ++t) {
    const cv::Vec3i& tri = face.triangles[t];
    const Eigen::Vector3d n = (X[tri[1]] - X[tri[0]]).cross(X[tri[2]] - X[tri[0]]);
    if (n.dot(X[tri[0]]) >= 0) continue;  // back face
    order.emplace_back(X[tri[0]].z() + X[tri[1]].z() + X[tri[2]].z(), int(t));
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const cv::Rect image(0, 0, frame.cols, frame.rows);
  cv::Mat patch, mask;
  for (const auto& [depth, t] : order) {
    const cv::Vec3i& tri = face.triangles[t];
    const cv::Point2f d[3] = {px[tri[0]], px[tri[1]], px[tri[2]]};
    const cv::Point2f s[3] = {face.uv[tri[0]], face.uv[tri[1]], face.uv[tri[2]]};
    const cv::Rect box = cv::boundingRect(std::vector<cv::Point2f>{d[0], d[1], d[2]}) & image;
    if (box.area() <= 0) continue;
    const cv::Point2f local[3] = {d[0] - cv::Point2f(box.tl()), d[1] - cv::Point2f(box.tl()),
                                  d[2] - cv::Point2f(box.tl())};
    const cv::Mat M = cv::getAffineTransform(s, local);
    cv::warpAffine(face.texture, patch, M, box.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    mask = cv::Mat::zeros(box.size(), CV_8U);
    const cv::Point ip[3] = {cv::Point(cvRound(local[0].x), cvRound(local[0].y)),
                             cv::Point(cvRound(local[1].x), cvRound(local[1].y)),
                             cv::Point(cvRound(local[2].x), cvRound(local[2].y))};
    cv::fillConvexPoly(mask, ip, 3, cv::Scalar(255), cv::LINE_8);
    patch.copyTo(frame(box), mask);
  }
}

cv::Mat trackingTestBackground(cv::Size size, unsigned seed) {
  cv::RNG rng(seed);
  cv::Mat bg(size, CV_8UC3, cv::Scalar(120, 130, 140));
  // One draw per statement: the order in which a call's arguments are evaluated is
  // unspecified, and gcc and clang differ, so draws inside one argument list would give each
  // compiler another image. The order below is the one gcc used when the tests' bounds were
  // measured (right to left), so those images are unchanged.
  for (int i = 0; i < 60; ++i) {
    const int ay = rng.uniform(0, size.height);
    const int ax = rng.uniform(0, size.width);
    const cv::Point a(ax, ay);
    const int c2 = rng.uniform(30, 230);
    const int c1 = rng.uniform(30, 230);
    const int c0 = rng.uniform(30, 230);
    const cv::Scalar col(c0, c1, c2);
    switch (i % 3) {
      case 0: {
        const int h = rng.uniform(10, size.height / 4);
        const int w = rng.uniform(10, size.width / 4);
        cv::rectangle(bg, a, a + cv::Point(w, h), col, cv::FILLED);
        break;
      }
      case 1: cv::circle(bg, a, rng.uniform(5, size.height / 8), col, cv::FILLED); break;
      default: {
        const int thickness = rng.uniform(1, 4);
        const int by = rng.uniform(0, size.height);
        const int bx = rng.uniform(0, size.width);
        cv::line(bg, a, cv::Point(bx, by), col, thickness);
      }
    }
  }
  cv::Mat noise(size, CV_8UC3);
  rng.fill(noise, cv::RNG::NORMAL, 0, 12);
  cv::add(bg, noise, bg);
  return bg;
}

const std::vector<std::string>& syntheticCaseNames() {
  static const std::vector<std::string> names{"translation", "yaw", "pitch", "roll", "depth",
                                              "combined", "lighting", "occluder", "drift"};
  return names;
}

SyntheticCase makeSyntheticCase(const std::string& name, const ProjectedFace& face, const PinholeCamera& cam,
                                int frames, double distanceMm) {
  const auto& names = syntheticCaseNames();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw std::invalid_argument("unknown synthetic case '" + name + "'");
  const int n = frames > 0 ? frames : (name == "drift" ? 1000 : 120);
  SyntheticCase c;
  c.name = name;
  c.lightGain.assign(n, 1.0);
  c.lightSlope.assign(n, 0.0);
  c.occluder.assign(n, cv::Rect());
  const Eigen::Vector3d t0(0, 0, distanceMm);
  for (int k = 0; k < n; ++k) {
    const double s = std::sin(2 * M_PI * k / n), s2 = std::sin(4 * M_PI * k / n);
    const double ramp = 0.5 - 0.5 * std::cos(2 * M_PI * k / n);  // 0 → 1 → 0
    EulerDeg e;
    Eigen::Vector3d t = t0;
    if (name == "translation") t += Eigen::Vector3d(60 * s, 40 * s2, 0);
    else if (name == "yaw") e.yaw = 45 * s;
    else if (name == "pitch") e.pitch = 30 * s;
    else if (name == "roll") e.roll = 30 * s;
    else if (name == "depth") t.z() += 150 * s;  // back and forth
    else if (name == "combined") {  // all six at once, starting frontal like every case
      const double s3 = std::sin(6 * M_PI * k / n);
      e = {30 * s, 15 * s3, 15 * s2};
      t += Eigen::Vector3d(30 * s2, 15 * s, 60 * s3);
    } else if (name == "lighting") {
      e.yaw = 20 * s;
      c.lightGain[k] = 1.0 - 0.4 * ramp;
      c.lightSlope[k] = 0.5 * ramp;
    } else if (name == "occluder") {
      e.yaw = 10 * s;
    } else if (name == "drift") {  // slow wandering that returns to frontal at the end
      e = {25 * std::sin(2 * M_PI * k / n) * std::sin(M_PI * k / n), 12 * s2 * std::sin(M_PI * k / n),
           8 * std::sin(6 * M_PI * k / n)};
      t += Eigen::Vector3d(20 * s2, 10 * s, 0);
    }
    c.truth.push_back(HeadPose::fromEuler(e, t));
  }
  if (name == "occluder") {
    // A hand-sized box (≈ 30 % of the face box's area) sweeps across the face from left to
    // right during the middle third of the sequence.
    const cv::Rect fb = faceBoxAt(face, c.truth[0], cam);
    const int w = int(0.45 * fb.width), h = int(0.65 * fb.height);
    const int k0 = n / 3, k1 = 2 * n / 3;
    for (int k = k0; k < k1; ++k) {
      const double a = double(k - k0) / (k1 - k0 - 1);
      const int x = int(fb.x - w + a * (fb.width + w));
      c.occluder[k] = cv::Rect(x, fb.y + fb.height / 6, w, h);
    }
  }
  return c;
}

cv::Mat renderSyntheticFrame(const SyntheticCase& c, int k, const ProjectedFace& face, const PinholeCamera& cam,
                             const cv::Mat& background) {
  cv::Mat frame;
  cv::resize(background, frame, cv::Size(cam.width, cam.height));
  drawProjectedFace(face, c.truth[k], cam, frame);
  if (c.occluder[k].area() > 0) {
    // A skin-coloured "hand" with knuckle lines: textured, so it is not trivially ignored.
    const cv::Rect r = c.occluder[k] & cv::Rect(0, 0, frame.cols, frame.rows);
    if (r.area() > 0) {
      frame(r).setTo(cv::Scalar(110, 150, 200));
      for (int y = c.occluder[k].y + 6; y < c.occluder[k].br().y; y += 9)
        cv::line(frame, {c.occluder[k].x, y}, {c.occluder[k].br().x, y + 3}, cv::Scalar(80, 110, 160), 2);
    }
  }
  if (c.lightGain[k] != 1.0 || c.lightSlope[k] != 0.0) {
    cv::Mat f32;
    frame.convertTo(f32, CV_32FC3);
    for (int y = 0; y < f32.rows; ++y) {
      auto* row = f32.ptr<cv::Vec3f>(y);
      for (int x = 0; x < f32.cols; ++x)
        row[x] *= float(c.lightGain[k] * (1 + c.lightSlope[k] * (double(x) / f32.cols - 0.5)));
    }
    f32.convertTo(frame, CV_8UC3);
  }
  return frame;
}

}  // namespace fc
