#include "ui/render/vtk_synthetic_renderer.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkImageReader2Factory.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace fc {

struct VtkSyntheticRenderer::Impl {
  vtkNew<vtkPoints> points;
  vtkNew<vtkPolyData> polyData;
  vtkNew<vtkPolyDataNormals> normals;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkLight> light;
  vtkNew<vtkRenderer> renderer;
  vtkSmartPointer<vtkRenderWindow> window;
  vtkNew<vtkUnsignedCharArray> rgb;
  vtkNew<vtkFloatArray> depth;
  bool textured = false;
};

namespace {

// fc::PinholeCamera → vtkCamera. The camera sits at the origin of the camera frame looking
// down +z with image-up = −y, so VTK's world frame IS the OpenCV camera frame and vertices
// can be given to VTK in camera coordinates unchanged.
void setPinhole(vtkCamera* cam, const PinholeCamera& pc) {
  cam->SetPosition(0, 0, 0);
  cam->SetFocalPoint(0, 0, 1);
  cam->SetViewUp(0, -1, 0);
  // VTK's view angle is vertical; with square pixels the horizontal focal follows from the aspect.
  cam->SetViewAngle(2.0 * std::atan(0.5 * pc.height / pc.fy) * 180.0 / M_PI);
  // Principal point. VTK puts the optical axis at NDC −WindowCenter. OpenGL pixel centres are
  // at i + 0.5 and rows count from the bottom, OpenCV's at i and from the top, so the axis
  // must land at GL x = cx + 0.5 and GL y = h − 0.5 − cy.
  const double ndcX = (pc.cx + 0.5 - 0.5 * pc.width) / (0.5 * pc.width);
  const double ndcY = (0.5 * pc.height - 0.5 - pc.cy) / (0.5 * pc.height);
  cam->SetWindowCenter(-ndcX, -ndcY);
}

}  // namespace

VtkSyntheticRenderer::VtkSyntheticRenderer(const AvatarMesh& avatar, double headWidthMm)
    : head_(avatar, headWidthMm), impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.points->SetDataTypeToDouble();
  d.points->SetNumberOfPoints(head_.vertexCount());
  vtkNew<vtkCellArray> cells;
  const Triangles& tris = head_.triangles();
  for (Eigen::Index f = 0; f < tris.rows(); ++f) {
    const vtkIdType ids[3] = {tris(f, 0), tris(f, 1), tris(f, 2)};
    cells->InsertNextCell(3, ids);
  }
  d.polyData->SetPoints(d.points);
  d.polyData->SetPolys(cells);

  vtkSmartPointer<vtkImageData> image;
  if (avatar.hasTexCoords && !avatar.texturePath.empty()) {
    vtkNew<vtkImageReader2Factory> factory;
    vtkSmartPointer<vtkImageReader2> reader;
    reader.TakeReference(factory->CreateImageReader2(avatar.texturePath.string().c_str()));
    if (!reader) throw std::runtime_error("no reader for texture " + avatar.texturePath.string());
    reader->SetFileName(avatar.texturePath.string().c_str());
    reader->Update();
    image = reader->GetOutput();
    if (!image || image->GetNumberOfPoints() == 0)
      throw std::runtime_error("cannot read texture " + avatar.texturePath.string());
    vtkNew<vtkFloatArray> uv;
    uv->SetNumberOfComponents(2);
    uv->SetNumberOfTuples(head_.vertexCount());
    for (const auto vh : avatar.mesh.vertices()) {
      const auto t = avatar.mesh.texcoord2D(vh);
      uv->SetTuple2(vh.idx(), t[0], t[1]);  // OBJ and VTK both put v = 0 at the image's bottom row
    }
    d.polyData->GetPointData()->SetTCoords(uv);
    d.textured = true;
  }

  // Smooth shading needs vertex normals that follow the (deformed, posed) surface each frame.
  d.normals->SetInputData(d.polyData);
  d.normals->ComputePointNormalsOn();
  d.normals->ComputeCellNormalsOff();
  d.normals->SplittingOff();         // one normal per vertex: keeps vertex ↔ point ids aligned
  d.normals->ConsistencyOff();       // the meshes' winding is already consistent
  d.normals->AutoOrientNormalsOff();
  d.mapper->SetInputConnection(d.normals->GetOutputPort());
  d.mapper->ScalarVisibilityOff();
  d.actor->SetMapper(d.mapper);
  if (d.textured) {
    vtkNew<vtkTexture> texture;
    texture->SetInputData(image);
    texture->InterpolateOn();
    d.actor->SetTexture(texture);
  }
  vtkProperty* prop = d.actor->GetProperty();
  prop->SetSpecular(0.0);
  prop->SetInterpolationToGouraud();

  d.light->SetLightTypeToSceneLight();
  d.light->PositionalOff();
  d.renderer->AutomaticLightCreationOff();
  d.renderer->AddLight(d.light);
  d.renderer->AddActor(d.actor);
  d.renderer->SetBackground(0, 0, 0);

  d.window = vtkSmartPointer<vtkRenderWindow>::New();  // the platform's window via the object factory
  d.window->SetOffScreenRendering(1);
  d.window->SetMultiSamples(0);  // no MSAA: the face's edge pixels are exactly the raster's
  d.window->AddRenderer(d.renderer);
}

VtkSyntheticRenderer::~VtkSyntheticRenderer() = default;

bool VtkSyntheticRenderer::textured() const { return impl_->textured; }

void VtkSyntheticRenderer::draw(const Positions* deformed, const HeadPose& pose, const SceneOptions& scene) {
  Impl& d = *impl_;
  const PinholeCamera& pc = scene.camera;
  if (std::abs(pc.fx - pc.fy) > 1e-9 * pc.fx)
    throw std::invalid_argument("VtkSyntheticRenderer: only square pixels (fx == fy) are supported");
  if (!scene.background.empty() &&
      (scene.background.cols != pc.width || scene.background.rows != pc.height || scene.background.type() != CV_8UC3))
    throw std::invalid_argument("VtkSyntheticRenderer: background must be a camera-sized BGR image");

  // Vertices go to VTK already in the camera frame (see setPinhole), computed by the same
  // SyntheticHead code that projectVertices uses: one truth for both.
  const Positions cam = head_.cameraVertices(deformed, pose);
  for (Eigen::Index i = 0; i < cam.rows(); ++i) d.points->SetPoint(i, cam(i, 0), cam(i, 1), cam(i, 2));
  d.points->Modified();

  if (d.window->GetSize()[0] != pc.width || d.window->GetSize()[1] != pc.height) d.window->SetSize(pc.width, pc.height);
  vtkCamera* vcam = d.renderer->GetActiveCamera();
  setPinhole(vcam, pc);
  const double zc = pose.translation.z();
  const double radius = 0.75 * head_.extentMm().norm();
  vcam->SetClippingRange(std::max(1.0, zc - radius), zc + radius);

  // Directional key light from azimuth/elevation, in the camera frame (it stays with the room,
  // not with the head): azimuth − = from the camera's left, elevation + = from above (−y).
  const double az = scene.lightAzimuthDeg * M_PI / 180.0, el = scene.lightElevationDeg * M_PI / 180.0;
  const Eigen::Vector3d toLight(std::sin(az) * std::cos(el), -std::sin(el), -std::cos(az) * std::cos(el));
  d.light->SetFocalPoint(pose.translation.x(), pose.translation.y(), pose.translation.z());
  d.light->SetPosition(pose.translation.x() + toLight.x(), pose.translation.y() + toLight.y(),
                       pose.translation.z() + toLight.z());
  d.light->SetIntensity(std::max(0.0, scene.lightGain));
  vtkProperty* prop = d.actor->GetProperty();
  prop->SetAmbient(scene.ambient);
  prop->SetDiffuse(1.0 - scene.ambient);
  if (d.textured) {
    prop->SetColor(1, 1, 1);
  } else {
    const cv::Vec3b c = scene.untexturedColour;
    prop->SetColor(c[2] / 255.0, c[1] / 255.0, c[0] / 255.0);
  }

  d.window->Render();
}

cv::Mat VtkSyntheticRenderer::readDepth(int w, int h) {
  impl_->window->GetZbufferData(0, 0, w - 1, h - 1, impl_->depth);
  const cv::Mat depthUp(h, w, CV_32F, impl_->depth->GetPointer(0));
  cv::Mat depth;
  cv::flip(depthUp, depth, 0);  // GL rows start at the bottom
  return depth;
}

cv::Mat VtkSyntheticRenderer::render(const Positions* deformed, const HeadPose& pose, const SceneOptions& scene) {
  Impl& d = *impl_;
  draw(deformed, pose, scene);
  const int w = scene.camera.width, h = scene.camera.height;
  // Read the back buffer (what was just drawn) and its depth: depth < 1 marks the face's
  // pixels, which is how the face is laid over the background without a colour key.
  d.window->GetPixelData(0, 0, w - 1, h - 1, 0, d.rgb);
  const cv::Mat rgbUp(h, w, CV_8UC3, d.rgb->GetPointer(0));
  cv::Mat face, mask;
  cv::flip(rgbUp, face, 0);
  cv::cvtColor(face, face, cv::COLOR_RGB2BGR);
  cv::compare(readDepth(w, h), 1.0f, mask, cv::CMP_LT);

  cv::Mat out = scene.background.empty() ? cv::Mat(h, w, CV_8UC3, cv::Scalar(128, 128, 128)) : scene.background.clone();
  face.copyTo(out, mask);
  return out;
}

std::vector<bool> VtkSyntheticRenderer::visibleVertices(const Positions* deformed, const HeadPose& pose,
                                                        const SceneOptions& scene) {
  draw(deformed, pose, scene);
  const int w = scene.camera.width, h = scene.camera.height;
  const cv::Mat depth = readDepth(w, h);
  double nearMm = 0, farMm = 0;
  impl_->renderer->GetActiveCamera()->GetClippingRange(nearMm, farMm);
  const Positions cam = head_.cameraVertices(deformed, pose);
  const ImagePoints uv = head_.projectVertices(deformed, pose, scene.camera);
  std::vector<bool> visible(static_cast<size_t>(cam.rows()), false);
  for (Eigen::Index i = 0; i < cam.rows(); ++i) {
    const int x = cvRound(uv(i, 0)), y = cvRound(uv(i, 1));
    if (x < 0 || y < 0 || x >= w || y >= h || cam(i, 2) <= 0) continue;
    // The farthest surface in the 3×3 neighbourhood; OpenGL depth d ∈ [0,1] back to camera z:
    // z = n·f / (f − d·(f − n)). Background (d = 1) is "infinitely far" and never hides.
    float dMax = 0;
    for (int yy = std::max(0, y - 1); yy <= std::min(h - 1, y + 1); ++yy)
      for (int xx = std::max(0, x - 1); xx <= std::min(w - 1, x + 1); ++xx) dMax = std::max(dMax, depth.at<float>(yy, xx));
    if (dMax >= 1.0f) {
      visible[size_t(i)] = true;
      continue;
    }
    const double zSurface = nearMm * farMm / (farMm - double(dMax) * (farMm - nearMm));
    visible[size_t(i)] = cam(i, 2) <= zSurface + kVisibilityToleranceMm;
  }
  return visible;
}

}  // namespace fc
