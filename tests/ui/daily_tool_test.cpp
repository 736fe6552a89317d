// The studio as an artist's daily tool (issue 20), in the real window under Xvfb: keys sent
// as a user types them, pixels and widget state read back. Video files play at their own
// rate and loop without a restart; F5/F6/F7 and one Redo work; Help lists the keys; markers
// stay and keep their colour; an avatar without landmarks gets guidance, not an RBF error;
// colour modes stay out of Live; the heat map has a legend and a too-wide width a warning;
// the docks give way at 1024×700; recording and playback show themselves; files get
// sensible names and places; a rig finds its mesh when moved; a cut-off rig reads plainly.
#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"
#include "core/rig/rig_io.h"
#include "gui_test_util.h"
#include "ui/studio/cluster_colours.h"
#include "ui/studio/cluster_panel.h"
#include "ui/studio/correspondence_panel.h"
#include "ui/studio/live_panel.h"
#include "ui/studio/live_session.h"
#include "ui/studio/live_source_view.h"
#include "ui/studio/live_workspace.h"
#include "ui/studio/main_window.h"
#include "ui/studio/paced_file_source.h"
#include "ui/studio/rig_document.h"
#include "ui/studio/rig_view.h"
#include "ui/studio/rig_workspace.h"
#include "ui/studio/shortcuts_dialog.h"
#include "ui/studio/studio_files.h"
#include "ui/studio/take.h"
#include "ui/studio/width_panel.h"
#include "core/clone/video_frame_source.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>

using namespace fc;
using namespace fc::ui;

namespace {

// A clip of the astronaut's photo drifting a little: a real face the tracker finds.
QString writeFaceClip(const QString& path, int frames, double fps) {
  const cv::Mat photo = cv::imread((resourceDir() / "avatars/astronaut_face/astronaut.png").string());
  if (photo.empty()) return {};
  cv::Mat base;
  cv::resize(photo, base, cv::Size(320, 320));
  cv::VideoWriter out(path.toStdString(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, cv::Size(320, 320));
  if (!out.isOpened()) return {};
  for (int i = 0; i < frames; ++i) {
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, (i % 6) - 3, 0, 1, 0);
    cv::Mat f;
    cv::warpAffine(base, f, shift, base.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    out.write(f);
  }
  return path;
}

QRgb pixelNear(const QImage& img, QPointF at, QColor want) {
  // The pixel within 4 px of `at` closest to `want` (markers are spheres, shaded).
  QRgb best = 0;
  int bestD = 1 << 30;
  for (int dy = -4; dy <= 4; ++dy)
    for (int dx = -4; dx <= 4; ++dx) {
      const QPoint p(int(at.x()) + dx, int(at.y()) + dy);
      if (!img.rect().contains(p)) continue;
      const QRgb c = img.pixel(p);
      const int d = std::abs(qRed(c) - want.red()) + std::abs(qGreen(c) - want.green()) + std::abs(qBlue(c) - want.blue());
      if (d < bestD) bestD = d, best = c;
    }
  return best;
}

int colourDistance(QRgb a, QColor b) {
  return std::abs(qRed(a) - b.red()) + std::abs(qGreen(a) - b.green()) + std::abs(qBlue(a) - b.blue());
}

}  // namespace

class DailyToolTest : public QObject {
  Q_OBJECT
  MainWindow* w_ = nullptr;
  QTemporaryDir tmp_;
  QStringList errors_;
  RigWorkspace* ws() { return w_->rigWorkspace(); }
  RigDocument* doc() { return ws()->document(); }
  LiveWorkspace* live() { return w_->liveWorkspace(); }

  bool load(const QString& mesh) {
    QSignalSpy loaded(w_, &MainWindow::avatarLoaded);
    w_->openAvatar(mesh);
    return loaded.wait(60000);
  }
  QImage grab() {
    QApplication::processEvents();
    return w_->rigView()->grabFramebuffer();
  }
  void key(int k, Qt::KeyboardModifiers mods = Qt::NoModifier) {
    // No window manager under Xvfb: make the window active as a click on it would.
    QApplication::setActiveWindow(w_);
    QTest::keyClick(w_->rigView(), Qt::Key(k), mods);
    QApplication::processEvents();
  }
  bool waitFor(const std::function<bool()>& done, int ms) {
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < ms) QTest::qWait(20);
    return done();
  }

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    w_ = new MainWindow;
    w_->setProperty("fcNeverAsk", true);
    w_->resize(1500, 950);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QVERIFY(load(QString::fromStdString(builtinAvatarPath().string())));
    connect(live(), &LiveWorkspace::errorOccurred, this, [this](const QString& m) { errors_ << m; });
    w_->activateWindow();
    w_->rigView()->setFocus();
  }
  void cleanupTestCase() { delete w_; }

  // 1. A file plays at its own rate and loops inside the source: times keep increasing.
  void videoFilePlaysAtItsRateAndLoopsWithoutRestart() {
    const QString clip = writeFaceClip(tmp_.filePath("face.avi"), 20, 10.0);
    QVERIFY(!clip.isEmpty());
    {
      PacedFileSource once([clip] { return std::make_unique<VideoFileSource>(clip.toStdString()); }, false, "face.avi");
      QElapsedTimer t;
      t.start();
      int n = 0;
      double last = -1;
      while (auto f = once.next()) {
        QVERIFY(f->timeSec > last);
        last = f->timeSec;
        ++n;
      }
      const double wall = t.elapsed() / 1000.0;
      qInfo("20 frames at 10 fps: played in %.3f s (media span %.3f s)", wall, last);
      QCOMPARE(n, 20);
      QVERIFY2(wall >= 0.95 * last, "not faster than the file's own clock");
    }
    {
      PacedFileSource looped([clip] { return std::make_unique<VideoFileSource>(clip.toStdString()); }, true, "face.avi");
      double last = -1;
      for (int i = 0; i < 45; ++i) {
        auto f = looped.next();
        QVERIFY(f);
        QCOMPARE(f->index, i);
        QVERIFY2(f->timeSec > last, "strictly increasing across loops");
        last = f->timeSec;
      }
      QCOMPARE(looped.loops(), 2);
    }
    // In the studio: the file name is shown, the pipeline is not restarted at the loop (frame
    // numbers go past one pass, one calibration only), and the take's times increase.
    LivePanel* panel = live()->panel();
    LiveSourceChoice c;
    c.kind = LiveSourceKind::VideoFile;
    c.path = clip;
    c.loop = true;
    panel->setSourceChoice(c);
    QVERIFY(panel->findChild<QComboBox*>("liveSourceCombo")->currentText().contains("face.avi"));
    std::vector<std::shared_ptr<const ClonedFrame>> frames;
    QObject scope;  // the connection ends with this test, passed or not
    connect(live()->session(), &LiveSession::frameReady, &scope,
            [&](std::shared_ptr<const ClonedFrame> f) { frames.push_back(std::move(f)); });
    errors_.clear();
    QVERIFY(live()->start());
    key(Qt::Key_F7);  // record
    QVERIFY(waitFor([&] { return live()->session()->fileLoops() >= 2 || !errors_.isEmpty(); }, 30000));
    QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("; ")));
    QVERIFY(panel->statusLabel()->isVisible());
    QVERIFY2(panel->statusLabel()->text().contains("REC"), qPrintable(panel->statusLabel()->text()));
    const QString stats = w_->findChild<QLabel*>("liveStatsLabel")->text();
    QVERIFY2(stats.contains("fps") && stats.contains("latency"), qPrintable("status bar: " + stats));
    const Take take = live()->session()->take();
    live()->stop();
    QVERIFY(!frames.empty());
    QVERIFY2(frames.back()->index >= 20, "one pipeline across the loop (a restart starts again at 0)");
    int calibrations = 0;
    for (size_t i = 0; i < frames.size(); ++i)
      calibrations += frames[i]->status == CloneStatus::Calibrating &&
                      (i == 0 || frames[i - 1]->status != CloneStatus::Calibrating);
    qInfo("%zu frames shown over %d loops, %d calibration(s), take of %zu frames", frames.size(),
          2, calibrations, take.frames.size());
    QVERIFY2(calibrations <= 1, "a loop does not re-calibrate");
    QVERIFY(take.frames.size() > 5);
    for (size_t i = 1; i < take.frames.size(); ++i) QVERIFY2(take.frames[i].timeSec > take.frames[i - 1].timeSec, "take times increase");
    // Stop clears the preview.
    QVERIFY(panel->sourceView()->image().isNull());
    panel->setSourceChoice(LiveSourceChoice{});
  }

  // 1b. Without loop, the end of the file ends live with a message, and the view is the rig's again.
  void endOfFileStopsLiveAndRestoresTheView() {
    const QString clip = writeFaceClip(tmp_.filePath("short.avi"), 8, 10.0);
    LiveSourceChoice c;
    c.kind = LiveSourceKind::VideoFile;
    c.path = clip;
    c.loop = false;
    live()->panel()->setSourceChoice(c);
    QSignalSpy ended(live()->session(), &LiveSession::finished);
    QVERIFY(live()->start());
    QVERIFY(!w_->rigView()->markersVisible());
    QVERIFY(ended.wait(30000));
    QApplication::processEvents();
    QVERIFY(!live()->session()->running());
    QVERIFY(w_->rigView()->markersVisible());
    QCOMPARE(live()->panel()->startButton()->text(), QStringLiteral("Start (F5)"));
    live()->panel()->setSourceChoice(LiveSourceChoice{});
  }

  // 10. Outer brows in a take recorded from the kphotoalbum clip (as in the issue): they were
  // one number because FaceAnalyser's residual-motion removal subtracted the eye corners' mean
  // from every row, also from rows expressionDisplacements() left at zero (face.headPoint()
  // found no head point for them), so both read −residual. Now only measured rows are corrected.
  void takeOfTheKphotoalbumClipKeepsTheOuterBrowsApart() {
    const QString movie = QStringLiteral(FC_TEST_DATA_DIR "/external/kphotoalbum/movie.avi");
    if (!QFile::exists(movie)) QSKIP("tests/data/external/kphotoalbum/movie.avi missing (scripts/fetch-test-data.sh)");
    LiveSourceChoice c;
    c.kind = LiveSourceKind::VideoFile;
    c.path = movie;
    c.loop = true;
    live()->panel()->setSourceChoice(c);
    errors_.clear();
    live()->session()->setRecording(true);
    QVERIFY(live()->start());
    QTest::qWait(6000);
    const Take take = live()->session()->take();
    live()->stop();
    live()->panel()->setSourceChoice(LiveSourceChoice{});
    QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("; ")));
    const int a = doc()->correspondenceOf(findFeaturePoint("4.6").value());
    const int b = doc()->correspondenceOf(findFeaturePoint("4.5").value());
    int nonZero = 0, same = 0;
    for (const TakeFrame& f : take.frames) {
      if (f.displacements.rows() <= std::max(a, b)) continue;
      if (f.displacements.row(a).isZero() && f.displacements.row(b).isZero()) continue;
      ++nonZero;
      same += (f.displacements.row(a) - f.displacements.row(b)).cwiseAbs().maxCoeff() < 1e-6f;
    }
    int innerSame = 0;
    const int ia = findFeaturePoint("4.2").value(), ib = findFeaturePoint("4.1").value();
    for (const TakeFrame& f : take.frames)  // frames where the inner brows moved at all
      innerSame += !(f.dv.row(ia).isZero() && f.dv.row(ib).isZero()) && (f.dv.row(ia) - f.dv.row(ib)).cwiseAbs().maxCoeff() < 1e-9;
    qInfo("movie.avi take: %zu frames, %d with brow motion, %d with 4.6 == 4.5, %d with 4.2 == 4.1 (dv)", take.frames.size(),
          nonZero, same, innerSame);
    // Unmeasured on this clip (the stabilised face has no head point for them), the outer brows
    // now read zero; what must never happen is one shared non-zero number.
    QVERIFY(innerSame == 0);
    QVERIFY2(same == 0, "the two outer brows are not one number");
  }

  // 2. F5 / F6 / F7 as typed, one Redo with two keys, and the Help list.
  void shortcutsDoWhatTheButtonsSay() {
    // The Live dock behind another tab: the keys still work.
    for (QDockWidget* d : ws()->docks())
      if (d->objectName() == "widthDock") d->raise();
    QApplication::processEvents();
    key(Qt::Key_F5);
    QVERIFY(live()->session()->running());
    QCOMPARE(live()->panel()->startButton()->text(), QStringLiteral("Stop (F5)"));
    QSignalSpy msgs(live(), &LiveWorkspace::message);
    key(Qt::Key_F6);
    QVERIFY(!msgs.isEmpty() && msgs.last().at(0).toString().startsWith("Calibrating"));
    key(Qt::Key_F7);
    QVERIFY(live()->session()->recording());
    key(Qt::Key_F7);
    QVERIFY(!live()->session()->recording());
    key(Qt::Key_F5);
    QVERIFY(!live()->session()->running());

    QAction* redo = w_->findChild<QAction*>("redoAction");
    QVERIFY(redo);
    const auto keys = redo->shortcuts();
    QCOMPARE(keys.count(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)), 1);
    QCOMPARE(keys.count(QKeySequence(Qt::CTRL | Qt::Key_Y)), 1);
    const int feature = findFeaturePoint("3.8").value();
    QVERIFY(doc()->correspondenceOf(feature) >= 0);
    doc()->clearFeature(feature);
    QVERIFY(doc()->correspondenceOf(feature) < 0);
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(doc()->correspondenceOf(feature) >= 0);
    key(Qt::Key_Y, Qt::ControlModifier);
    QVERIFY2(doc()->correspondenceOf(feature) < 0, "Ctrl+Y redoes");
    key(Qt::Key_Z, Qt::ControlModifier);
    key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY2(doc()->correspondenceOf(feature) < 0, "Ctrl+Shift+Z redoes");
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(doc()->correspondenceOf(feature) >= 0);

    w_->findChild<QAction*>("shortcutsAction")->trigger();
    auto* dialog = w_->findChild<ShortcutsDialog*>("shortcutsDialog");
    QVERIFY(dialog);
    QVERIFY(QTest::qWaitForWindowExposed(dialog));
    QStringList rows;
    for (int r = 0; r < dialog->table()->rowCount(); ++r)
      rows << dialog->table()->item(r, 0)->text() + " = " + dialog->table()->item(r, 1)->text();
    const QString all = rows.join("\n");
    for (const char* want : {"F5", "F6", "F7", "Ctrl+Shift+Z", "Ctrl+Y", "Ctrl+S", "Ctrl+O"})
      QVERIFY2(all.contains(want), qPrintable(QStringLiteral("%1 missing from\n%2").arg(want, all)));
    dialog->close();
  }

  // 3. Markers are drawn, keep their colour when another point is cleared, and come back
  // after live and after a take's playback; table, list and markers agree on colours.
  void markersStayAndColoursFollowThePoint() {
    QVERIFY(w_->rigView()->markersVisible());
    const int keep = findFeaturePoint("8.4").value();   // a mouth corner
    const int cleared = findFeaturePoint("3.8").value();
    const Rig& rig = doc()->rig();
    const int v = rig.correspondences[size_t(doc()->correspondenceOf(keep))].vertex;
    const QColor want = featureColour(keep);
    QImage before = grab();
    const QPointF at = w_->rigView()->vertexToWidget(v) * w_->rigView()->devicePixelRatioF();
    QVERIFY2(colourDistance(pixelNear(before, at, want), want) < 120, "the marker is drawn in its point's colour");
    doc()->clearFeature(cleared);
    QImage after = grab();
    QVERIFY2(colourDistance(pixelNear(after, at, want), want) < 120, "clearing another point does not re-colour it");
    // The table, the cluster list and the marker: one colour.
    auto* table = ws()->correspondencePanel()->findChild<QTableWidget*>("correspondenceTable");
    QCOMPARE(table->item(keep, 0)->background().color().rgb(), want.rgb());
    const int k = doc()->correspondenceOf(keep);
    auto* legend = ws()->clusterPanel()->findChild<QListWidget*>("clusterLegend");
    const QImage swatch = legend->item(k)->icon().pixmap(14, 14).toImage();
    QCOMPARE(swatch.pixel(7, 7), want.rgb());
    // The unassigned point is named in the view.
    QVERIFY2(w_->rigView()->note().contains("3.8"), qPrintable(w_->rigView()->note()));
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(doc()->correspondenceOf(cleared) >= 0);

    // Live hides the markers; a take's end brings them back.
    QVERIFY(live()->start());
    live()->session()->setRecording(true);
    QVERIFY(waitFor([&] { return live()->session()->take().frames.size() >= 8; }, 30000));
    live()->panel()->recordButton()->setChecked(false);
    QVERIFY(!w_->rigView()->markersVisible());
    QSignalSpy ended(live()->session(), &LiveSession::finished);
    live()->panel()->playButton()->click();
    QVERIFY(live()->session()->playing());
    QVERIFY(waitFor([&] { return live()->panel()->statusLabel()->text().contains("Playing take"); }, 5000));
    QVERIFY(ended.wait(30000));
    QApplication::processEvents();
    QVERIFY2(w_->rigView()->markersVisible(), "markers back after the take ends");
    QVERIFY(!live()->panel()->statusLabel()->text().contains("Playing"));
  }

  // 5. Colour modes stay out of Live; the heat map has a legend; a too-wide width warns.
  void colourModesStayOutOfLiveAndTheHeatMapExplainsItself() {
    ClusterPanel* clusters = ws()->clusterPanel();
    clusters->setColourBy(ClusterPanel::Influence);
    ws()->selectFeature(-1);
    QVERIFY(!w_->rigView()->heatLegendVisible());
    QVERIFY(w_->rigView()->note().contains("influence"));
    const double skinAuthoring = fc::test::fractionSkinTone(grab());
    QVERIFY2(skinAuthoring > 0.02, "nothing selected: the texture, not a solid dark blue");
    const int brow = findFeaturePoint("4.6").value();
    ws()->selectFeature(brow);
    QVERIFY(w_->rigView()->heatLegendVisible());
    const double skinHeat = fc::test::fractionSkinTone(grab());
    QVERIFY(live()->start());
    QVERIFY(waitFor([&] { return live()->session()->framesShown() > 3; }, 30000));
    const double skinLive = fc::test::fractionSkinTone(grab());
    qInfo("skin-tone share of the view: authoring/none %.3f, heat map %.3f, live %.3f", skinAuthoring, skinHeat, skinLive);
    QVERIFY2(skinLive > 2 * skinHeat + 0.01, "live shows the textured avatar, not the heat map");
    QVERIFY(!w_->rigView()->heatLegendVisible());
    live()->stop();
    QVERIFY(w_->rigView()->heatLegendVisible());

    WidthPanel* widths = ws()->widthPanel();
    QVERIFY2(widths->reachWarning()->isHidden(), qPrintable(widths->reachWarning()->text()));
    const int k = doc()->correspondenceOf(brow);
    doc()->setWidthOverride(k, doc()->mesh().bounds().diagonal().norm() * 0.6);
    QApplication::processEvents();
    QVERIFY(!widths->reachWarning()->isHidden());
    QVERIFY2(widths->reachWarning()->text().contains("4.6"), qPrintable(widths->reachWarning()->text()));
    doc()->clearWidthOverride(k);
    QApplication::processEvents();
    QVERIFY(widths->reachWarning()->isHidden());
    // The Widths table fills its width after a rule change (it left a gap).
    auto* rule = widths->findChild<QComboBox*>("widthRuleCombo");
    auto* table = widths->findChild<QTableWidget*>("widthTable");
    const WidthRule before = doc()->rig().widthRule;
    for (int i = 0; i < rule->count(); ++i)
      if (WidthRule(rule->itemData(i).toInt()) != before) {
        doc()->setWidthRule(WidthRule(rule->itemData(i).toInt()));
        break;
      }
    QApplication::processEvents();
    int columns = 0;
    for (int c = 0; c < table->columnCount(); ++c) columns += table->columnWidth(c);
    QVERIFY2(columns >= table->viewport()->width() - 2, qPrintable(QStringLiteral("%1 of %2 px").arg(columns).arg(table->viewport()->width())));
    doc()->setWidthRule(before);
    clusters->setColourBy(ClusterPanel::Texture);
  }

  // 6. At 1024×700 the view keeps at least half the width.
  void docksGiveWayInASmallWindow() {
    const QSize old = w_->size();
    w_->resize(1024, 700);
    QTest::qWait(300);
    QApplication::processEvents();
    const double share = double(w_->rigView()->width()) / w_->width();
    qInfo("1024×700: the 3D view is %d px of %d (%.0f %%)", w_->rigView()->width(), w_->width(), 100 * share);
    QVERIFY(share >= 0.5);
    QVERIFY2(live()->panel()->readoutLabel()->wordWrap() == false, "the read-out never wraps mid-figure");
    w_->resize(old);
    QTest::qWait(200);
  }

  // 8. Files: suggested names and folders, .take.json, compact takes, a rig that finds its
  // mesh when moved, a cut-off rig in plain words.
  void filesHaveSensibleNamesPlacesAndErrors() {
    const QString builtin = QString::fromStdString(builtinAvatarPath().string());
    QVERIFY(isBuiltinResource(builtin));
    const QString suggested = suggestedFileFor(builtin, "rigs", ".rig.json");
    QVERIFY2(!isBuiltinResource(suggested) && suggested.endsWith("astronaut_face.rig.json"), qPrintable(suggested));
    QCOMPARE(LiveWorkspace::withTakeSuffix("/x/mytake"), QStringLiteral("/x/mytake.take.json"));
    QCOMPARE(LiveWorkspace::withTakeSuffix("/x/mytake.json"), QStringLiteral("/x/mytake.take.json"));
    QCOMPARE(LiveWorkspace::withTakeSuffix("/x/a.take.json"), QStringLiteral("/x/a.take.json"));
    QVERIFY(LiveWorkspace::suggestedTakeName().endsWith(".take.json"));

    // A take of 100 frames: about one line a frame, and it reads back.
    Take t;
    t.featureCount = doc()->rig().featureCount();
    t.meshHash = doc()->rig().mesh.hash;
    for (int i = 0; i < 100; ++i) {
      TakeFrame f;
      f.timeSec = i / 30.0;
      f.status = "tracked";
      f.displacements = FeatureDisplacementsF::Constant(t.featureCount, 3, 0.1f * float(i));
      t.frames.push_back(f);
    }
    const QString takePath = tmp_.filePath("a.take.json");
    writeTake(t, takePath);
    QFile file(takePath);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const int lines = file.readAll().count('\n');
    qInfo("a 100-frame take: %d lines", lines);
    QVERIFY(lines <= 110);
    const Take back = readTake(takePath);
    QCOMPARE(back.frames.size(), t.frames.size());
    QCOMPARE(back.frames[57].displacements(2, 1), t.frames[57].displacements(2, 1));

    // Rig and mesh: saved side by side, then the rig alone moves; then both move together.
    namespace fs = std::filesystem;
    const fs::path root = tmp_.path().toStdString();
    fs::create_directories(root / "meshes");
    fs::create_directories(root / "rigs");
    for (const char* f : {"astronaut_face.obj", "astronaut_face.mtl", "astronaut.png", "landmarks.json"})
      fs::copy_file(builtinAvatarPath().parent_path() / f, root / "meshes" / f);
    QVERIFY(load(QString::fromStdString((root / "meshes/astronaut_face.obj").string())));
    const QString rigPath = QString::fromStdString((root / "rigs/face.rig.json").string());
    QVERIFY(w_->saveRig(rigPath));
    const Rig saved = readRig(rigPath.toStdString());
    QCOMPARE(QString::fromStdString(saved.mesh.path), QStringLiteral("../meshes/astronaut_face.obj"));
    QVERIFY(fs::path(saved.mesh.absolutePath).is_absolute());
    fs::create_directories(root / "elsewhere/deeper");
    fs::copy_file(rigPath.toStdString(), root / "elsewhere/deeper/face.rig.json");
    QCOMPARE(resolveRigMeshPath(saved, root / "elsewhere/deeper/face.rig.json"), fs::path(saved.mesh.absolutePath));
    fs::create_directories(root / "moved/rigs");
    fs::rename(root / "meshes", root / "moved/meshes");
    fs::copy_file(rigPath.toStdString(), root / "moved/rigs/face.rig.json");
    QCOMPARE(resolveRigMeshPath(saved, root / "moved/rigs/face.rig.json").lexically_normal(),
             (root / "moved/meshes/astronaut_face.obj").lexically_normal());
    QSignalSpy opened(w_, &MainWindow::rigLoaded);
    w_->openRig(QString::fromStdString((root / "moved/rigs/face.rig.json").string()));
    QVERIFY(opened.wait(60000));

    // A rig cut off half-way: the error says so in words, not the parser's exception id.
    std::string text;
    {
      std::ifstream in(rigPath.toStdString());
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    const QString cut = tmp_.filePath("cut.rig.json");
    {
      std::ofstream out(cut.toStdString());
      out << text.substr(0, text.size() / 2);
    }
    QSignalSpy failed(w_, &MainWindow::rigFileFailed);
    w_->openRig(cut);
    QVERIFY(failed.wait(30000));
    const QString msg = failed.first().at(1).toString();
    qInfo("cut-off rig: %s", qPrintable(msg));
    QVERIFY2(msg.contains("ends before the rig does") && !msg.contains("json.exception"), qPrintable(msg));
    for (auto* box : w_->findChildren<QMessageBox*>()) box->close();
    QVERIFY(load(QString::fromStdString(builtinAvatarPath().string())));
  }

  // 4. An avatar without landmarks: guidance in the view, and Live says what it needs
  // instead of "RbfDeformer: no centres". Last: it leaves Suzanne open.
  void avatarWithoutLandmarksGetsGuidance() {
    QVERIFY(live()->start());  // live on the astronaut, then Suzanne opens
    errors_.clear();
    QVERIFY(load(QString::fromStdString(builtinAvatarPath("suzanne").string())));
    QApplication::processEvents();
    QCOMPARE(doc()->rig().featureCount(), 0);
    QVERIFY(!live()->session()->running());
    QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("; ")));
    QVERIFY(w_->findChild<QMessageBox*>("liveErrorBox") == nullptr);
    QVERIFY2(w_->rigView()->note().contains("no feature points"), qPrintable(w_->rigView()->note()));
    QVERIFY(w_->rigView()->markersVisible());
    QSignalSpy msgs(live(), &LiveWorkspace::message);
    key(Qt::Key_F5);
    QVERIFY(!live()->session()->running());
    QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("; ")));
    QVERIFY(!msgs.isEmpty() && msgs.last().at(0).toString().contains("Correspondences"));
    // The note is drawn over the view (a label on the GL widget): its top-left has the note's yellow.
    QApplication::processEvents();
    const QImage img = w_->rigView()->grab().toImage();
    int yellow = 0;
    for (int y = 0; y < img.height() / 5; ++y)
      for (int x = 0; x < img.width() / 2; ++x) {
        const QRgb c = img.pixel(x, y);
        yellow += qRed(c) > 200 && qGreen(c) > 170 && qBlue(c) < 140;
      }
    QVERIFY2(yellow > 100, "the guidance is drawn in the view");
  }
};

int main(int argc, char** argv) {
  VtkOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FaceClonerTest");
  DailyToolTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "daily_tool_test.moc"
