// Rig authoring in the real window under Xvfb: assign a correspondence by clicking the
// rendered mesh, mirror it, change a width and watch the influence heat map change, undo,
// test-pose deformation, save/reopen, a malformed rig file, and live-deformation speed.
#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/mesh/save_avatar_mesh.h"
#include "core/rig/rig_io.h"
#include "core/rig/subdivide_mesh.h"
#include "gui_test_util.h"
#include "ui/studio/cluster_panel.h"
#include "ui/studio/correspondence_panel.h"
#include "ui/studio/main_window.h"
#include "ui/studio/rig_document.h"
#include "ui/studio/rig_view.h"
#include "ui/studio/rig_workspace.h"
#include "ui/studio/width_panel.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTest>

#include <filesystem>
#include <fstream>

using namespace fc;
using namespace fc::ui;

class RigAuthoringTest : public QObject {
  Q_OBJECT

  MainWindow* w_ = nullptr;
  RigWorkspace* ws() { return w_->rigWorkspace(); }
  RigDocument* doc() { return ws()->document(); }

  QImage grab() {
    QApplication::processEvents();
    return w_->rigView()->grabFramebuffer();
  }

  bool load(const QString& mesh) {
    QSignalSpy loaded(w_, &MainWindow::avatarLoaded);
    w_->openAvatar(mesh);
    return loaded.wait(60000);
  }

 private slots:
  void initTestCase() {
    w_ = new MainWindow;
    w_->setProperty("fcNeverAsk", true);  // no modal "save changes?" prompts in tests
    w_->resize(1500, 950);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QVERIFY(load(QString::fromStdString(builtinAvatarPath().string())));
  }

  void cleanupTestCase() { delete w_; }

  void defaultAvatarIsSeededFromLandmarks() {
    QCOMPARE(doc()->rig().featureCount(), int(extendedFeaturePoints().size()));
    QCOMPARE(doc()->rig().correspondences[size_t(doc()->correspondenceOf(kRightEyeOuter))].vertex, 33);
    QVERIFY(!doc()->isModified());
  }

  void clickOnTheMeshAssignsTheVertexUnderTheCursor() {
    const int feature = kRightEyeOuter;  // 3.12
    ws()->selectFeature(feature);
    // A vertex at least 20 px from every marker (a click near a marker grabs the marker).
    int target = -1;
    for (int v = 100; v < doc()->mesh().vertexCount() && target < 0; ++v) {
      const QPointF p = w_->rigView()->vertexToWidget(v);
      bool clear = true;
      for (const auto& c : doc()->rig().correspondences)
        clear = clear && QLineF(p, w_->rigView()->vertexToWidget(c.vertex)).length() >= 20;
      if (clear && w_->rigView()->pickVertex(p.toPoint()) == v) target = v;
    }
    QVERIFY(target >= 0);
    const QPointF at = w_->rigView()->vertexToWidget(target);
    fc::test::sendClick(w_->rigView(), at.toPoint());
    QApplication::processEvents();
    const int k = doc()->correspondenceOf(feature);
    QVERIFY(k >= 0);
    const int chosen = doc()->rig().correspondences[size_t(k)].vertex;
    qInfo("clicked at (%.0f, %.0f) over vertex %d: assigned %d", at.x(), at.y(), target, chosen);
    QCOMPARE(chosen, target);
    QVERIFY(doc()->isModified());
    // The correspondence table shows it.
    QCOMPARE(ws()->correspondencePanel()->table()->item(feature, 2)->text(), QString::number(target));
    // Undo puts the landmark vertex back.
    w_->findChild<QAction*>("undoAction")->trigger();
    QCOMPARE(doc()->rig().correspondences[size_t(doc()->correspondenceOf(feature))].vertex, 33);
    QVERIFY(!doc()->isModified());
  }

  void draggingAMarkerMovesItsCorrespondence() {
    const int feature = findFeaturePoint("8.1").value();
    ws()->selectFeature(-1);
    const QPoint from = w_->rigView()->vertexToWidget(0).toPoint();  // 8.1 sits on vertex 0
    const int target = 11;
    const QPoint to = w_->rigView()->vertexToWidget(target).toPoint();
    RigView* v = w_->rigView();
    fc::test::sendDrag(v, from, to, Qt::LeftButton, 5);
    QCOMPARE(doc()->rig().correspondences[size_t(doc()->correspondenceOf(feature))].vertex, target);
    QCOMPARE(ws()->selectedFeature(), feature);
    doc()->undoStack()->undo();
    QCOMPARE(doc()->rig().correspondences[size_t(doc()->correspondenceOf(feature))].vertex, 0);
    // A plain click on a marker selects its feature and changes nothing.
    fc::test::sendClick(v, w_->rigView()->vertexToWidget(33).toPoint());
    QCOMPARE(ws()->selectedFeature(), kRightEyeOuter);
    QVERIFY(!doc()->isModified());
  }

  void mirrorAssignsThePartnerAcrossTheSymmetryPlane() {
    doc()->clearFeature(kLeftEyeOuter);
    QCOMPARE(doc()->correspondenceOf(kLeftEyeOuter), -1);
    QCOMPARE(ws()->correspondencePanel()->table()->item(kLeftEyeOuter, 3)->text(), QStringLiteral("unassigned"));
    doc()->mirrorFeature(kRightEyeOuter);
    const int k = doc()->correspondenceOf(kLeftEyeOuter);
    QVERIFY(k >= 0);
    const auto p = doc()->rest();
    const int v = doc()->rig().correspondences[size_t(k)].vertex;
    // The mirror of vertex 33 lands close to the annotated left outer corner 263.
    const double err = (p.row(v) - p.row(263)).norm();
    qInfo("mirror of 33 → %d, %.2f units from landmark 263", v, err);
    QVERIFY(err < 6.0);
    QVERIFY(p(v, 0) > 0);  // subject's left is +X
    doc()->undoStack()->undo();
    doc()->undoStack()->undo();
    QCOMPARE(doc()->rig().correspondences[size_t(doc()->correspondenceOf(kLeftEyeOuter))].vertex, 263);
  }

  void widthChangeChangesTheInfluenceHeatMapAndUndoRestoresIt() {
    ws()->clusterPanel()->setColourBy(ClusterPanel::Influence);
    const int feature = findFeaturePoint("8.4").value();  // right mouth corner
    ws()->selectFeature(feature);
    const int k = doc()->correspondenceOf(feature);
    QCOMPARE(ws()->widthPanel()->selectedCluster(), k);
    const Rig before = doc()->rig();
    const QImage narrow = grab();
    QSlider* slider = ws()->widthPanel()->slider();
    QVERIFY(slider->isEnabled());
    const double sigmaBefore = before.effectiveSigma(k);
    slider->setValue(std::min(slider->maximum(), ws()->widthPanel()->sigmaToSlider(sigmaBefore * 2.5)));
    QVERIFY(doc()->rig().effectiveSigma(k) > 2 * sigmaBefore);
    QCOMPARE(doc()->rig().effectiveRule(k), WidthRule::Manual);
    const QImage wide = grab();
    const double changed = fc::test::fractionChanged(narrow, wide);
    qInfo("σ %.2f → %.2f changed %.1f%% of the view's pixels", sigmaBefore, doc()->rig().effectiveSigma(k), 100 * changed);
    QVERIFY2(changed > 0.01, "a wider Gaussian spreads the heat map");
    w_->findChild<QAction*>("undoAction")->trigger();
    QVERIFY(doc()->rig() == before);
    const double residual = fc::test::fractionChanged(narrow, grab());
    QVERIFY2(residual < 0.002, "undo restores the heat map");
    ws()->clusterPanel()->setColourBy(ClusterPanel::Texture);
  }

  void testPoseDeformsTheMeshAndResetRestoresIt() {
    const int feature = findFeaturePoint("8.4").value();
    const QImage rest = grab();
    ws()->setTestDisplacement(feature, Eigen::Vector3d(-12, 10, 0));  // a smile-like pull
    const QImage posed = grab();
    const double changed = fc::test::fractionChanged(rest, posed);
    qInfo("test pose changed %.1f%% of the pixels; one deformation step %.3f ms", 100 * changed, ws()->lastDeformMs());
    QVERIFY(changed > 0.003);
    ws()->resetPose();
    QVERIFY(fc::test::fractionChanged(rest, grab()) < 0.002);
  }

  void saveReopenGivesTheSameRig() {
    doc()->setWidthOverride(2, 17.5);
    doc()->assignFeature(findFeaturePoint("8.1").value(), 11);
    const Rig edited = doc()->rig();
    const QString path = QDir::temp().filePath("fc_gui_rig.json");
    QVERIFY(w_->saveRig(path));
    QVERIFY(!doc()->isModified());
    // Start again from the landmarks, then reopen the file.
    w_->newRig();
    QVERIFY(doc()->rig().correspondences != edited.correspondences);
    QSignalSpy loaded(w_, &MainWindow::rigLoaded);
    w_->openRig(path);
    QVERIFY(loaded.wait(20000));
    const Rig& back = doc()->rig();
    QVERIFY(back.correspondences == edited.correspondences);
    QVERIFY(back.labels() == edited.labels());
    QVERIFY(back.widths == edited.widths);
    QVERIFY(back.overrides == edited.overrides);
    QCOMPARE(doc()->rigPath(), QFileInfo(path).absoluteFilePath());
  }

  void malformedRigFileShowsAnErrorAndKeepsTheDocument() {
    const Rig kept = doc()->rig();
    const QString bad = QDir::temp().filePath("fc_gui_bad_rig.json");
    {
      std::ifstream in(QDir::temp().filePath("fc_gui_rig.json").toStdString());
      nlohmann::json j = nlohmann::json::parse(in);
      j["correspondences"][0]["vertex"] = "not a number";
      std::ofstream(bad.toStdString()) << j.dump();
    }
    QSignalSpy failed(w_, &MainWindow::rigFileFailed);
    w_->openRig(bad);
    QVERIFY(failed.wait(20000));
    const QString msg = failed.first().at(1).toString();
    qInfo("error shown: %s", qPrintable(msg));
    QVERIFY2(msg.contains("correspondences[0].vertex"), "the message names the field");
    auto* box = w_->findChild<QMessageBox*>("rigLoadErrorBox");
    QVERIFY(box && box->isVisible());
    box->close();
    QVERIFY(doc()->rig() == kept);
  }

  void liveDeformationSpeed() {
    // Figures, not limits: drag steps per second on the default avatar and on ≈113k vertices.
    auto measure = [&](const char* what) {
      const int feature = findFeaturePoint("8.3").value();
      QElapsedTimer t;
      t.start();
      const int steps = 30;
      for (int i = 0; i < steps; ++i) {
        ws()->setTestDisplacement(feature, Eigen::Vector3d(0.3 * i, 0.2 * i, 0));
        w_->rigView()->repaint();  // includes the VTK render of the new frame
      }
      const double fps = steps / (t.nsecsElapsed() / 1e9);
      qInfo("%s: %.1f fps while dragging (deformation step %.2f ms)", what, fps, ws()->lastDeformMs());
      ws()->resetPose();
      return fps;
    };
    QVERIFY(measure("default avatar (468 vertices)") > 0);

    const auto big = std::filesystem::temp_directory_path() / "fc_big_avatar";
    std::filesystem::create_directories(big);
    saveAvatarMesh(loopSubdivide(loadAvatarMesh(builtinAvatarPath()), 4), big / "face.ply");
    std::filesystem::copy_file(builtinAvatarPath().parent_path() / "landmarks.json", big / "landmarks.json",
                               std::filesystem::copy_options::overwrite_existing);
    QVERIFY(load(QString::fromStdString((big / "face.ply").string())));
    QVERIFY(doc()->mesh().vertexCount() > 100000);
    QCOMPARE(doc()->rig().featureCount(), int(extendedFeaturePoints().size()));
    QVERIFY(measure("subdivided avatar") > 0);
  }
};

int main(int argc, char** argv) {
  VtkOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FaceClonerTest");
  RigAuthoringTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "rig_authoring_test.moc"
