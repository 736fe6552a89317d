// A big mesh opens without freezing the studio (issue 9): a 10 ms heartbeat on the GUI thread
// records its longest gap from openAvatar until a second after the mesh's first frame is on
// screen. Reading, clustering, the RBF weights and the view's data (a decimated preview above
// PreparedAvatar::previewThreshold() faces) are made on the loader's worker; the GUI thread only
// installs them and draws the preview. The window must show the mesh, say it is a preview, and
// clicks must still name vertices of the full mesh.
//
// Mesh: the default avatar after FC_BIG_MESH_LEVELS rounds of Loop subdivision (default 5:
// ≈ 450k vertices, 900k faces: above the preview threshold, a few seconds). 6 ≈ 1.8M, 7 ≈ 7.2M;
// FC_BIG_MESH_VERTICES=n cuts the top n vertices (by height) out of the next level up (5000000:
// from level 7, the face above the mouth, one piece); FC_BIG_MESH=/path loads a file. FC_PREVIEW_ABOVE=n
// changes the threshold (a huge n draws the full mesh: the figure before the preview).
// Figures: docs/reliability.md.
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/mesh/save_avatar_mesh.h"
#include "core/rig/subdivide_mesh.h"
#include "gui_test_util.h"
#include "ui/studio/avatar_loader.h"
#include "ui/studio/live_session.h"
#include "ui/studio/live_workspace.h"
#include "ui/studio/main_window.h"
#include "ui/studio/rig_document.h"
#include "ui/studio/rig_view.h"
#include "ui/studio/rig_workspace.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace fc;
using namespace fc::ui;

namespace {

// A `keep`-vertex piece of `m`: the vertices above a height chosen so that `keep` of them are
// (a horizontal cut through the face: one contiguous surface), the faces among them, and the
// vertices in their original order.
AvatarMesh firstVertices(const AvatarMesh& m, int keep) {
  std::vector<float> y(size_t(m.vertexCount()));
  for (auto v : m.mesh.vertices()) y[size_t(v.idx())] = m.mesh.point(v)[1];
  std::vector<float> sorted = y;
  std::nth_element(sorted.begin(), sorted.end() - keep, sorted.end());
  const float cut = *(sorted.end() - keep);
  std::vector<int> slot(size_t(m.vertexCount()), -1);
  for (size_t v = 0; v < y.size(); ++v)
    if (y[v] >= cut) slot[v] = 0;
  std::vector<TriMesh::FaceHandle> faces;
  for (auto f : m.mesh.faces()) {
    bool inside = true;
    for (auto v : m.mesh.fv_range(f)) inside = inside && slot[size_t(v.idx())] >= 0;
    if (inside) faces.push_back(f);
  }
  int next = 0;  // renumber in the original order
  for (int& s : slot)
    if (s >= 0) s = next++;
  AvatarMesh out;
  out.hasTexCoords = m.hasTexCoords;
  out.texturePath = m.texturePath;
  for (int v = 0; v < m.vertexCount(); ++v)
    if (slot[size_t(v)] >= 0) {
      const auto h = out.mesh.add_vertex(m.mesh.point(TriMesh::VertexHandle(v)));
      if (m.hasTexCoords) out.mesh.set_texcoord2D(h, m.mesh.texcoord2D(TriMesh::VertexHandle(v)));
    }
  for (auto f : faces) {
    std::vector<TriMesh::VertexHandle> c;
    for (auto v : m.mesh.fv_range(f)) c.push_back(TriMesh::VertexHandle(slot[size_t(v.idx())]));
    out.mesh.add_face(c);
  }
  out.mesh.update_normals();
  return out;
}

QString bigMesh() {
  const QByteArray given = qgetenv("FC_BIG_MESH");
  if (!given.isEmpty()) return QString::fromLocal8Bit(given);
  const int keep = qEnvironmentVariableIntValue("FC_BIG_MESH_VERTICES");
  int levels = qEnvironmentVariableIsSet("FC_BIG_MESH_LEVELS") ? qEnvironmentVariableIntValue("FC_BIG_MESH_LEVELS") : 5;
  if (keep > 0) levels = int(std::ceil(std::log(std::max(1.0, keep / 468.0)) / std::log(4.0)));
  const std::string name = "fc_big_mesh_" + std::to_string(levels) + (keep > 0 ? "_patch" + std::to_string(keep) : "");
  const auto dir = std::filesystem::temp_directory_path() / name;
  const auto file = dir / "face.ply";
  if (!std::filesystem::exists(file)) {
    std::filesystem::create_directories(dir);
    QElapsedTimer t;
    t.start();
    AvatarMesh m = loopSubdivide(loadAvatarMesh(builtinAvatarPath()), levels);
    if (keep > 0 && keep < m.vertexCount()) m = firstVertices(m, keep);
    saveAvatarMesh(m, file);
    std::filesystem::copy_file(builtinAvatarPath().parent_path() / "landmarks.json", dir / "landmarks.json",
                               std::filesystem::copy_options::overwrite_existing);
    qInfo("generated %s (%d vertices) in %.1f s", file.c_str(), m.vertexCount(), t.nsecsElapsed() / 1e9);
  }
  return QString::fromStdString(file.string());
}

// The GUI thread's longest gap between two ticks of a 10 ms timer: how long it froze.
class StallMeter : public QObject {
 public:
  StallMeter() {
    timer_.setInterval(10);
    connect(&timer_, &QTimer::timeout, this, [this] {
      const qint64 gap = since_.restart();
      ++ticks_;
      if (gap > longest_) longest_ = gap, longestAt_ = clock_.elapsed();
      if (gap > 250) gaps_ << QStringLiteral("%1 ms at %2 s").arg(gap).arg(clock_.elapsed() / 1000.0, 0, 'f', 1);
    });
  }
  void start() {
    clock_.start();
    since_.start();
    timer_.start();
  }
  void stop() {
    // The gap still open counts too (a freeze that lasts until now).
    longest_ = std::max(longest_, since_.elapsed());
    timer_.stop();
  }
  qint64 longestMs() const { return longest_; }
  qint64 longestAtMs() const { return longestAt_; }
  qint64 elapsedMs() const { return clock_.elapsed(); }
  int ticks() const { return ticks_; }
  QString gaps() const { return gaps_.isEmpty() ? QStringLiteral("none over 250 ms") : gaps_.join(", "); }

 private:
  QTimer timer_;
  QElapsedTimer clock_, since_;
  qint64 longest_ = 0, longestAt_ = 0;
  int ticks_ = 0;
  QStringList gaps_;
};

}  // namespace

class BigMeshTest : public QObject {
  Q_OBJECT

  MainWindow* w_ = nullptr;

 private slots:
  void initTestCase() {
    if (qEnvironmentVariableIsSet("FC_PREVIEW_ABOVE"))
      PreparedAvatar::setPreviewThreshold(qEnvironmentVariableIntValue("FC_PREVIEW_ABOVE"));
    w_ = new MainWindow;
    w_->setProperty("fcNeverAsk", true);
    w_->resize(1400, 900);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QSignalSpy loaded(w_, &MainWindow::avatarLoaded);
    w_->openAvatar(QString::fromStdString(builtinAvatarPath().string()));
    QVERIFY(loaded.wait(60000));
  }

  void cleanupTestCase() { delete w_; }

  void bigMeshOpensWithoutFreezingAndShowsAPreview() {
    const QString big = bigMesh();
    w_->rigView()->grabFramebuffer();  // the small avatar's frame is not part of the measurement
    StallMeter meter;
    AvatarLoadResult result;
    auto done = connect(w_->loader(), &AvatarLoader::finished, this, [&](const AvatarLoadResult& r) { result = r; });
    QSignalSpy loaded(w_, &MainWindow::avatarLoaded);
    meter.start();
    w_->openAvatar(big);
    QVERIFY(loaded.wait(900000));
    const qint64 loadedAtMs = meter.elapsedMs();
    disconnect(done);
    // The window paints the new mesh by itself (its first render, inside this wait), then idles.
    QTest::qWait(1500);
    meter.stop();
    // Read the pixels back (one more render, outside the measurement).
    QElapsedTimer render;
    render.start();
    const QImage frame = w_->rigView()->grabFramebuffer();
    const double renderMs = render.nsecsElapsed() / 1e6;

    RigView* view = w_->rigView();
    const double covered = fc::test::fractionDifferentFrom(frame, AvatarView::backgroundColor());
    const bool preview = view->isPreview();
    const QString status = w_->findChild<QLabel*>("meshLabel")->text();
    qInfo("%d vertices, %d faces: drawn %d triangles (%s); worker: read %.0f ms, view/preview %.0f ms, rig %.0f ms, "
          "weights %.0f ms, job %.0f ms; loaded after %lld ms; GUI thread: install view %.0f ms + document %.0f ms, "
          "a render %.0f ms; heartbeat %d ticks, longest stall %lld ms (at %.1f s); stalls: %s; mesh covers %.0f%% "
          "of the view; status \"%s\"",
          w_->avatar()->vertexCount(), w_->avatar()->faceCount(), view->drawnTriangles(), preview ? "preview" : "full",
          result.loadMs, result.viewMs, result.prepareMs, result.deformerMs, result.jobMs,
          static_cast<long long>(loadedAtMs), w_->lastInstallTimes().viewMs, w_->lastInstallTimes().documentMs,
          renderMs, meter.ticks(), static_cast<long long>(meter.longestMs()), meter.longestAtMs() / 1000.0,
          qPrintable(meter.gaps()), 100 * covered, qPrintable(status));

    QVERIFY2(covered > 0.05, "the window shows the mesh");
    QVERIFY2(w_->rigWorkspace()->deformer() != nullptr, "the weights came with the load: the test pose works at once");
    QCOMPARE(w_->rigWorkspace()->deformer()->vertexCount(), w_->avatar()->vertexCount());
    if (w_->avatar()->faceCount() > PreparedAvatar::previewThreshold()) {
      QVERIFY2(preview, "a mesh above the threshold is drawn through a preview");
      QVERIFY(view->drawnTriangles() < w_->avatar()->faceCount() / 2);
      QVERIFY2(status.contains("preview"), qPrintable(status));
      // Preview points are vertices of the full mesh, at their positions.
      const auto& drawn = view->displayedVertices();
      QCOMPARE(qsizetype(drawn.size()), qsizetype(view->avatarPolyData()->GetNumberOfPoints()));
      for (size_t i = 0; i < drawn.size(); i += drawn.size() / 50 + 1) {
        QVERIFY(drawn[i] >= 0 && drawn[i] < w_->avatar()->vertexCount());
        double p[3];
        view->avatarPolyData()->GetPoint(vtkIdType(i), p);
        QVERIFY((view->vertexPosition(drawn[i]) - Eigen::Vector3d(p[0], p[1], p[2])).norm() < 1e-6);
      }
      // A click names the full mesh's vertex nearest to the surface point under the cursor.
      Eigen::Vector3d hit;
      const int v = view->pickVertex(QPoint(view->width() / 2, view->height() / 2), &hit);
      QVERIFY(v >= 0 && v < w_->avatar()->vertexCount());
      const double d = (view->vertexPosition(v) - hit).norm();
      for (int u = 0; u < w_->avatar()->vertexCount(); u += 997)
        QVERIFY2((view->vertexPosition(u) - hit).norm() >= d - 1e-9, "the picked vertex is the nearest one");
    }
    // Measured on the shared 2-core machine under load (docs/reliability.md): 0.6–0.7 s with the
    // preview (its first render; the progress dialog's first show is 0.4–0.5 s), 1.6 s when this
    // mesh is drawn whole with the weights already off the GUI thread, ≈ 2.5 s before that. The
    // bound sits between, with room for the other builds' load.
    const qint64 boundMs = qEnvironmentVariableIsSet("FC_STALL_BOUND_MS") ? qEnvironmentVariableIntValue("FC_STALL_BOUND_MS") : 1250;
    QVERIFY2(meter.longestMs() < boundMs, qPrintable(QStringLiteral("the GUI thread froze for %1 ms").arg(meter.longestMs())));
  }

  // After an edit of a big mesh's rig the weights are rebuilt on a worker: the window keeps
  // turning, the test pose waits for them, and they arrive for the edited rig.
  void editRebuildsTheWeightsOffTheGuiThread() {
    RigWorkspace* ws = w_->rigWorkspace();
    RigDocument* doc = ws->document();
    if (doc->mesh().vertexCount() <= RigWorkspace::kBackgroundDeformerVertices) QSKIP("mesh too small for the background path");
    QSignalSpy ready(ws, &RigWorkspace::deformerReady);
    StallMeter meter;
    meter.start();
    doc->setWidthOverride(0, 7.5);
    QVERIFY2(ws->isPreparingDeformer(), "the weights are being rebuilt");
    QVERIFY2(ws->deformer() == nullptr, "no stale weights meanwhile");
    QVERIFY(ready.wait(600000));
    QTest::qWait(300);
    meter.stop();
    QVERIFY(ws->deformer() != nullptr);
    QCOMPARE(ws->deformer()->vertexCount(), doc->mesh().vertexCount());
    qInfo("weights of %d vertices rebuilt after an edit; longest GUI stall meanwhile %lld ms (%s)", doc->mesh().vertexCount(),
          static_cast<long long>(meter.longestMs()), qPrintable(meter.gaps()));
    QVERIFY2(meter.longestMs() < 1250, "the edit does not freeze the window");
  }

  // The live view on the big avatar: its rig (the live session's own RBF solve) is made on a
  // worker at the start and after an edit; meanwhile the start has returned, or the old rig
  // keeps driving, and the frames after rigApplied() carry the edited rig.
  void liveEditSolvesTheRigOffTheGuiThread() {
    RigWorkspace* ws = w_->rigWorkspace();
    RigDocument* doc = ws->document();
    if (doc->mesh().vertexCount() <= LiveSession::kBackgroundRigVertices) QSKIP("mesh too small for the background path");
    LiveWorkspace* live = w_->liveWorkspace();
    LiveSession* session = live->session();
    QStringList errors;
    connect(live, &LiveWorkspace::errorOccurred, this, [&](const QString& m) { errors << m; });
    std::shared_ptr<const ClonedFrame> last;
    connect(session, &LiveSession::frameReady, this, [&](std::shared_ptr<const ClonedFrame> f) { last = std::move(f); });
    StallMeter starting;
    starting.start();
    QElapsedTimer startClock;
    startClock.start();
    QVERIFY(live->start());
    const qint64 startMs = startClock.elapsed();
    QVERIFY2(session->preparingRig(), "the start returns before the rig is solved");
    QVERIFY(session->running());
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 120000 && errors.isEmpty() && !last) QTest::qWait(20);
    starting.stop();
    qInfo("live start on %d vertices: the call took %lld ms, first frame after %lld ms; longest GUI stall %lld ms (%s)",
          doc->mesh().vertexCount(), static_cast<long long>(startMs), static_cast<long long>(t.elapsed()),
          static_cast<long long>(starting.longestMs()), qPrintable(starting.gaps()));
    QVERIFY2(errors.isEmpty(), qPrintable(errors.join("; ")));
    QVERIFY2(last, "the live view delivers frames of the big avatar");

    {
      StallMeter idle;
      idle.start();
      QTest::qWait(3000);
      idle.stop();
      qInfo("live, no edit: longest GUI stall %lld ms (%s)", static_cast<long long>(idle.longestMs()), qPrintable(idle.gaps()));
    }
    QSignalSpy applied(session, &LiveSession::rigApplied);
    StallMeter meter;
    meter.start();
    QElapsedTimer editClock;
    editClock.start();
    doc->setWidthOverride(1, 6.5);
    const qint64 editMs = editClock.elapsed();
    // The behaviour under test: the edit returns before the live rig is solved (synchronously
    // it returned only after the solve, ≈ 0.5 s of RBF weights at 450k vertices).
    QVERIFY2(session->preparingRig(), "the live rig is being solved on a worker");
    doc->setWidthOverride(1, 6.0);  // a second edit meanwhile (a dragged slider): waits, then wins
    QVERIFY(applied.wait(600000));
    while (session->preparingRig() && t.elapsed() < 600000) QTest::qWait(20);
    // Frames already past the deformation stage carry the old rig; the next ones the new.
    QElapsedTimer handOver;
    handOver.start();
    while (handOver.elapsed() < 60000 && !(last->retargeter && last->retargeter->rig() == doc->rig())) QTest::qWait(20);
    meter.stop();
    QVERIFY2(errors.isEmpty(), qPrintable(errors.join("; ")));
    QVERIFY(last);
    QVERIFY2(last->retargeter && last->retargeter->rig() == doc->rig(), "the frames follow the last edit");
    // Not bounded: with the live pipeline, the demo's software rendering and two solves (the
    // editor's weights and the live rig) on 2 shared cores, the GUI thread waits for a core
    // even when it has nothing to do (measured 1.3–1.9 s here, against 1.7 s with the solve on the
    // GUI thread; the profile of the GUI thread showed only drawing).
    qInfo("live rig of %d vertices solved after two edits (%d hand-overs); the edit call took %lld ms; longest GUI stall %lld ms (%s)",
          doc->mesh().vertexCount(), int(applied.count()), static_cast<long long>(editMs),
          static_cast<long long>(meter.longestMs()), qPrintable(meter.gaps()));
    live->stop();
  }
};

int main(int argc, char** argv) {
  VtkOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FaceClonerTest");
  BigMeshTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "big_mesh_test.moc"
