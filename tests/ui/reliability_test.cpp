// Nothing lost, nothing frozen (issue 9, studio half), in the real window under Xvfb:
// a save keeps the previous file as .bak; an edited rig is autosaved; a studio killed with
// SIGKILL is offered for recovery at the next start and recovers the unsaved rig exactly;
// a clean close leaves no autosave; a big mesh loads while the event loop keeps turning, and
// Cancel keeps the avatar that was open.
//
// The crash is real: this binary runs itself as a child ("--crash-child"), which edits a rig,
// waits for its autosave and is then killed by the parent.
//
// Big-mesh figures: the mesh is the default avatar after FC_BIG_MESH_LEVELS rounds of Loop
// subdivision (default 4: ≈113k vertices, a few seconds). 6 gives ≈1.9M, 7 ≈7.5M vertices;
// FC_BIG_MESH=/path/mesh.ply loads a given file instead (docs/reliability.md).
#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/mesh/save_avatar_mesh.h"
#include "core/rig/rig_io.h"
#include "core/rig/subdivide_mesh.h"
#include "gui_test_util.h"
#include "ui/studio/autosave_store.h"
#include "ui/studio/avatar_loader.h"
#include "ui/studio/file_backup.h"
#include "ui/studio/main_window.h"
#include "ui/studio/recovery_dialog.h"
#include "ui/studio/rig_autosave.h"
#include "ui/studio/rig_document.h"
#include "ui/studio/rig_view.h"
#include "ui/studio/rig_workspace.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QThreadPool>
#include <QTimer>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace fc;
using namespace fc::ui;

namespace {

QString defaultAvatar() { return QString::fromStdString(builtinAvatarPath().string()); }

QByteArray contents(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QStringList autosaveFiles() { return QDir(autosaveFolder()).entryList(QDir::Files); }

bool loadInto(MainWindow* w, const QString& mesh) {
  QSignalSpy loaded(w, &MainWindow::avatarLoaded);
  w->openAvatar(mesh);
  return loaded.wait(120000);
}

// The child: open the default avatar, save a rig, edit it, wait for the autosave, write the
// unsaved rig where the parent can compare, then idle until killed.
int runCrashChild(const QString& rigPath, const QString& expectedPath) {
  auto* w = new MainWindow;  // never deleted: the process is killed
  w->setProperty("fcNeverAsk", true);
  w->show();
  if (!loadInto(w, defaultAvatar()) || !w->saveRig(rigPath)) return 3;
  w->autosave()->setIntervalSeconds(1);
  QSignalSpy written(w->autosave(), &RigAutosave::written);
  RigDocument* doc = w->rigWorkspace()->document();
  doc->setWidthOverride(3, 21.25);
  doc->assignFeature(findFeaturePoint("8.1").value(), 11);
  if (!written.wait(30000)) return 4;
  std::ofstream(expectedPath.toStdString()) << rigToText(doc->rig());
  std::printf("AUTOSAVED\n");
  std::fflush(stdout);
  return QApplication::exec();
}

}  // namespace

class ReliabilityTest : public QObject {
  Q_OBJECT

  MainWindow* w_ = nullptr;
  RigDocument* doc() { return w_->rigWorkspace()->document(); }
  QString tmp(const QString& name) { return QDir::temp().filePath("fc_reliability_" + name); }

  QImage grab() {
    QApplication::processEvents();
    return w_->rigView()->grabFramebuffer();
  }

  QString bigMesh() {
    const QByteArray given = qgetenv("FC_BIG_MESH");
    if (!given.isEmpty()) return QString::fromLocal8Bit(given);
    const int levels = qEnvironmentVariableIsSet("FC_BIG_MESH_LEVELS") ? qEnvironmentVariableIntValue("FC_BIG_MESH_LEVELS") : 4;
    const auto dir = std::filesystem::temp_directory_path() / ("fc_reliability_big" + std::to_string(levels));
    const auto file = dir / "face.ply";
    if (!std::filesystem::exists(file)) {
      std::filesystem::create_directories(dir);
      QElapsedTimer t;
      t.start();
      saveAvatarMesh(loopSubdivide(loadAvatarMesh(builtinAvatarPath()), levels), file);
      // Its landmarks: Loop subdivision keeps the original vertices first, so the fresh rig
      // seeds 16 correspondences and K-means runs over all vertices (the slow O(N) step).
      std::filesystem::copy_file(builtinAvatarPath().parent_path() / "landmarks.json", dir / "landmarks.json",
                                 std::filesystem::copy_options::overwrite_existing);
      qInfo("generated %s (%d levels) in %.1f s", file.c_str(), levels, t.nsecsElapsed() / 1e9);
    }
    return QString::fromStdString(file.string());
  }

  // Offers the recovery with "open the default avatar" as the usual start (which sets
  // fellBack) and clicks Recover; false when the dialog did not show.
  bool acceptRecoveryWithFallback(bool& fellBack) {
    w_->offerRecovery([this, &fellBack] {
      fellBack = true;
      w_->openAvatar(defaultAvatar());
    });
    auto* box = w_->findChild<RecoveryDialog*>("recoveryDialog");
    if (!box || !box->isVisible()) return false;
    QTest::mouseClick(box->findChild<QPushButton*>("recoverButton"), Qt::LeftButton);
    return true;
  }

 private slots:
  void initTestCase() {
    // XDG_DATA_HOME is this test's own folder: whatever an earlier run left is stale.
    for (const QString& f : autosaveFiles()) QFile::remove(QDir(autosaveFolder()).filePath(f));
    w_ = new MainWindow;
    w_->setProperty("fcNeverAsk", true);  // no modal "save changes?" prompts in tests
    w_->resize(1500, 950);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QVERIFY(loadInto(w_, defaultAvatar()));
  }

  void cleanupTestCase() { delete w_; }

  void secondSaveKeepsTheFirstAsBackup() {
    const QString path = tmp("rig.json");
    QFile::remove(path);
    QFile::remove(backupPathFor(path));
    QVERIFY(w_->saveRig(path));
    QVERIFY2(!QFile::exists(backupPathFor(path)), "a first save has nothing to back up");
    const QByteArray first = contents(path);
    QVERIFY(!first.isEmpty());

    doc()->setWidthOverride(1, 14.5);
    QVERIFY(w_->saveRig(path));
    const QByteArray second = contents(path);
    QVERIFY2(second != first, "the edit is in the saved file");
    QCOMPARE(contents(backupPathFor(path)), first);
    QVERIFY(readRig(path.toStdString()).overrides.at(1) == 14.5);
    QVERIFY(readRig(backupPathFor(path).toStdString()).overrides.count(1) == 0);

    // Export over an existing file keeps it the same way.
    const QString exported = tmp("export.json");
    QFile::remove(backupPathFor(exported));
    QVERIFY(w_->exportConfiguration(exported));
    const QByteArray exportedFirst = contents(exported);
    doc()->setWidthOverride(1, 9.0);
    QVERIFY(w_->exportConfiguration(exported));
    QCOMPARE(contents(backupPathFor(exported)), exportedFirst);
    QVERIFY(contents(exported) != exportedFirst);
    QVERIFY(w_->saveRig(path));
  }

  void editIsAutosavedAndSavingRemovesIt() {
    RigAutosave* a = w_->autosave();
    a->setIntervalSeconds(1);
    const QString file = a->session().rigFile();
    QVERIFY(!QFile::exists(file));
    QSignalSpy written(a, &RigAutosave::written);
    doc()->setWidthOverride(2, 11.0);
    QVERIFY(written.wait(20000));
    QVERIFY(QFile::exists(file));
    QVERIFY2(readRig(file.toStdString()) == doc()->rig(), "the autosave holds the unsaved rig");
    qInfo("autosave of the default avatar's rig: %.1f ms on the worker, %.2f ms on the GUI thread", a->lastWriteMs(),
          a->lastSnapshotMs());
    // Back to the saved state by undo: the saved file is the document again.
    doc()->undoStack()->undo();
    QVERIFY(!doc()->isModified());
    QTRY_VERIFY_WITH_TIMEOUT(!QFile::exists(file), 5000);
    // Edit and save: no autosave outlives a save.
    doc()->setWidthOverride(2, 12.0);
    QVERIFY(written.wait(20000));
    QVERIFY(QFile::exists(file));
    QVERIFY(w_->saveRig(doc()->rigPath()));
    QTRY_VERIFY_WITH_TIMEOUT(!QFile::exists(file), 5000);
    a->setIntervalSeconds(0);
  }

  void killedStudioIsOfferedForRecovery() {
    const QString rigPath = tmp("crashed.rig.json");
    const QString expected = tmp("crashed.expected.json");
    QFile::remove(rigPath);
    QFile::remove(expected);
    QProcess child;
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QCoreApplication::applicationFilePath(), {"--crash-child", rigPath, expected});
    QVERIFY(child.waitForStarted(10000));
    QByteArray out;
    QElapsedTimer t;
    t.start();
    while (!out.contains("AUTOSAVED") && child.state() == QProcess::Running && t.elapsed() < 120000)
      if (child.waitForReadyRead(1000)) out += child.readAllStandardOutput();
    QVERIFY2(out.contains("AUTOSAVED"), out.constData());
    child.kill();  // SIGKILL: no destructor, no close event, the lock stays behind
    QVERIFY(child.waitForFinished(10000));
    const Rig unsaved = readRig(expected.toStdString());
    QVERIFY2(!(unsaved == readRig(rigPath.toStdString())), "the child's rig has unsaved changes");

    bool declined = false;
    w_->offerRecovery([&] { declined = true; });
    auto* box = w_->findChild<RecoveryDialog*>("recoveryDialog");
    QVERIFY2(box && box->isVisible(), "a recovery is offered");
    QVERIFY(!declined);
    QVERIFY2(box->informativeText().contains(QFileInfo(rigPath).fileName()), qPrintable(box->informativeText()));
    QSignalSpy recovered(w_, &MainWindow::rigRecovered);
    auto* recover = box->findChild<QPushButton*>("recoverButton");
    QVERIFY(recover);
    QTest::mouseClick(recover, Qt::LeftButton);
    QVERIFY(recovered.wait(30000));
    QVERIFY(!declined);

    QVERIFY2(doc()->rig() == unsaved, "the recovered rig is the unsaved state");
    QVERIFY2(doc()->isModified(), "a recovered rig is unsaved");
    QVERIFY(w_->isWindowModified());
    QCOMPARE(doc()->rigPath(), QFileInfo(rigPath).absoluteFilePath());
    // The autosave now belongs to this session: not offered again while we run.
    QVERIFY(QFile::exists(w_->autosave()->session().rigFile()));
    QVERIFY(findRecoverableRigs().isEmpty());
    w_->offerRecovery([&] { declined = true; });
    QVERIFY2(declined, "nothing left to offer");

    // Saving the recovered rig backs up the file the child saved and drops the autosave.
    const QByteArray childSaved = contents(rigPath);
    QVERIFY(w_->saveRig(rigPath));
    QCOMPARE(contents(backupPathFor(rigPath)), childSaved);
    QVERIFY(readRig(rigPath.toStdString()).correspondences == unsaved.correspondences);
    QVERIFY(!QFile::exists(w_->autosave()->session().rigFile()));
  }

  void discardDeletesTheAutosave() {
    // A crash leftover made by hand: a rig file whose lock nobody holds.
    const QString orphan = QDir(autosaveFolder()).filePath("orphan-test.rig.json");
    writeRig(doc()->rig(), orphan.toStdString());
    bool declined = false;
    w_->offerRecovery([&] { declined = true; });
    auto* box = w_->findChild<RecoveryDialog*>("recoveryDialog");
    QVERIFY(box && box->isVisible());
    QTest::mouseClick(box->findChild<QPushButton*>("discardButton"), Qt::LeftButton);
    QTRY_VERIFY(declined);  // the usual start goes on
    QVERIFY(!QFile::exists(orphan));
    QVERIFY(findRecoverableRigs().isEmpty());
  }

  // Recover whose load does not end with the rig open (its mesh is gone; the user cancels the
  // load) must go on with the usual start — in the studio the default avatar and the demo —
  // instead of leaving a window without an avatar. The autosave stays for the next launch.
  void recoveryThatFailsFallsBackToTheUsualStart() {
    const QString orphan = QDir(autosaveFolder()).filePath("orphan-gone.rig.json");
    Rig r = doc()->rig();
    r.mesh.path = "/nonexistent/fc-gone/face.obj";
    writeRig(r, orphan.toStdString());
    QSignalSpy loaded(w_, &MainWindow::avatarLoaded);
    bool fellBack = false;
    QVERIFY(acceptRecoveryWithFallback(fellBack));
    QTRY_VERIFY_WITH_TIMEOUT(fellBack, 30000);
    QTRY_COMPARE_WITH_TIMEOUT(loaded.count(), 1, 30000);  // the default avatar: it may be open already
    QCOMPARE(w_->avatar()->vertexCount(), 468);
    if (auto* err = w_->findChild<QMessageBox*>("rigLoadErrorBox")) err->close();
    QVERIFY2(QFile::exists(orphan), "the autosave is kept: offered again at the next launch");
    QFile::remove(orphan);
  }

  void cancelledRecoveryFallsBackToTheUsualStart() {
    // A rig of the big mesh, so that its load lasts long enough to be cancelled.
    const QString big = bigMesh();
    const AvatarMesh mesh = loadAvatarMesh(big.toStdString());
    Rig r;
    QVERIFY(RigDocument::freshRig(mesh, mesh.positions(), big, &r, nullptr));
    const QString orphan = QDir(autosaveFolder()).filePath("orphan-big.rig.json");
    writeRig(r, orphan.toStdString());
    w_->loader()->setShowDelay(0);
    QSignalSpy loaded(w_, &MainWindow::avatarLoaded);
    bool fellBack = false;
    QVERIFY(acceptRecoveryWithFallback(fellBack));
    QProgressDialog* dialog = w_->loader()->progressDialog();
    QVERIFY(dialog->isVisible());
    QVERIFY(!fellBack);
    QTest::mouseClick(dialog->findChild<QPushButton*>(), Qt::LeftButton);
    w_->loader()->setShowDelay(400);
    QVERIFY2(fellBack, "Cancel goes on with the usual start at once");
    QTRY_COMPARE_WITH_TIMEOUT(loaded.count(), 1, 30000);
    QCOMPARE(w_->avatar()->vertexCount(), 468);
    QThreadPool::globalInstance()->waitForDone(600000);  // the abandoned read
    QVERIFY(QFile::exists(orphan));
    QFile::remove(orphan);
  }

  void cleanCloseLeavesNoAutosave() {
    auto* w = new MainWindow;
    w->setProperty("fcNeverAsk", true);
    w->show();
    QVERIFY(loadInto(w, defaultAvatar()));
    w->autosave()->setIntervalSeconds(1);
    QSignalSpy written(w->autosave(), &RigAutosave::written);
    w->rigWorkspace()->document()->setWidthOverride(0, 8.0);
    QVERIFY(written.wait(20000));
    const QString file = w->autosave()->session().rigFile();
    const QString lock = QDir(autosaveFolder()).filePath(w->autosave()->session().id() + ".lock");
    QVERIFY(QFile::exists(file));
    QVERIFY(QFile::exists(lock));
    QVERIFY(w->close());  // unsaved changes, discarded (fcNeverAsk): a clean close all the same
    QVERIFY(!QFile::exists(file));
    delete w;
    QVERIFY2(!QFile::exists(lock), "the session marker goes with the window");
    QVERIFY(findRecoverableRigs().isEmpty());
  }

  void bigMeshLoadKeepsTheEventLoopTurning() {
    const QString big = bigMesh();
    // A timer the GUI thread serves while the mesh is read and clustered: a freeze would stop it.
    int ticks = 0;
    qint64 longestGapMs = 0;
    QElapsedTimer sinceTick;
    QTimer heartbeat;
    heartbeat.setInterval(10);
    QElapsedTimer total;
    QStringList longGaps;  // where the GUI thread stalled, for the report
    connect(&heartbeat, &QTimer::timeout, this, [&] {
      ++ticks;
      const qint64 gap = sinceTick.restart();
      longestGapMs = std::max(longestGapMs, gap);
      if (gap > 100) longGaps << QStringLiteral("%1 ms at %2 ms").arg(gap).arg(total.elapsed());
    });
    AvatarLoader* loader = w_->loader();
    loader->setShowDelay(0);
    bool dialogShown = false;
    int ticksWhileLoading = -1;
    AvatarLoadResult result;
    qint64 resultAtMs = 0;  // connected after the window's handler: includes its GUI-thread work
    auto done = connect(loader, &AvatarLoader::finished, this, [&](const AvatarLoadResult& r) {
      ticksWhileLoading = ticks;
      resultAtMs = total.elapsed();
      result = r;
    });
    QSignalSpy loaded(w_, &MainWindow::avatarLoaded);
    grab();  // paint what is pending first: the heartbeat measures the load, not the last test's render
    total.start();
    sinceTick.start();
    heartbeat.start();
    w_->openAvatar(big);
    const qint64 openReturnedMs = total.elapsed();  // the GUI thread's share of starting a load
    dialogShown = loader->progressDialog()->isVisible();
    QVERIFY(loaded.wait(600000));
    const qint64 shownAtMs = total.elapsed();
    heartbeat.stop();
    disconnect(done);
    loader->setShowDelay(400);
    QVERIFY(!loader->progressDialog()->isVisible());
    QCOMPARE(w_->avatar()->vertexCount(), int(result.mesh->vertexCount()));
    QCOMPARE(doc()->rig().featureCount(), int(extendedFeaturePoints().size()));
    qInfo("%d vertices: read %.0f ms, fresh rig (hash + K-means) %.0f ms, whole job %.0f ms on the worker; result after %lld ms, "
          "shown after %lld ms; GUI thread after the worker: view %.0f ms, document (rig, deformer, colours) %.0f ms; "
          "openAvatar returned after %lld ms; heartbeat ticks while loading %d; stalls: %s",
          w_->avatar()->vertexCount(), result.loadMs, result.prepareMs, result.jobMs, static_cast<long long>(resultAtMs),
          static_cast<long long>(shownAtMs), w_->lastInstallTimes().viewMs, w_->lastInstallTimes().documentMs,
          static_cast<long long>(openReturnedMs), ticksWhileLoading, qPrintable(longGaps.join(", ")));
    QVERIFY2(ticksWhileLoading >= 3, "the GUI thread kept serving events while the mesh loaded");
    QVERIFY2(dialogShown, "a progress dialog with Cancel is shown while loading");

    // Autosave of the big rig, measured on the worker (copy + JSON + atomic write).
    w_->autosave()->setIntervalSeconds(1);
    QSignalSpy written(w_->autosave(), &RigAutosave::written);
    doc()->setWidthOverride(0, 5.0);  // the edit itself (deformer, colours) is not the autosave's
    ticks = 0;
    longestGapMs = 0;
    longGaps.clear();
    sinceTick.restart();
    heartbeat.start();
    QVERIFY(written.wait(120000));
    heartbeat.stop();
    qInfo("autosave of the %d-vertex rig: %.0f ms on the worker, %.2f ms on the GUI thread, %lld KB; "
          "longest heartbeat gap meanwhile %lld ms (includes the render of the edit)",
          w_->avatar()->vertexCount(), w_->autosave()->lastWriteMs(), w_->autosave()->lastSnapshotMs(),
          static_cast<long long>(QFileInfo(w_->autosave()->session().rigFile()).size() / 1024),
          static_cast<long long>(longestGapMs));
    w_->autosave()->setIntervalSeconds(0);
  }

  void cancelKeepsTheAvatarThatWasOpen() {
    QVERIFY(loadInto(w_, defaultAvatar()));
    const AvatarMesh* before = w_->avatar();
    const Rig rigBefore = doc()->rig();
    const QImage imgBefore = grab();
    AvatarLoader* loader = w_->loader();
    loader->setShowDelay(0);
    QSignalSpy loaded(w_, &MainWindow::avatarLoaded);
    QSignalSpy cancelled(w_, &MainWindow::loadCancelled);
    w_->openAvatar(bigMesh());
    QProgressDialog* dialog = loader->progressDialog();
    QVERIFY(dialog->isVisible());
    QPushButton* cancel = dialog->findChild<QPushButton*>();
    QVERIFY(cancel);
    QTest::mouseClick(cancel, Qt::LeftButton);
    loader->setShowDelay(400);
    QCOMPARE(cancelled.count(), 1);
    QVERIFY(!w_->isLoading());
    QVERIFY(!dialog->isVisible());
    // Let the abandoned read end; its result must be dropped.
    QThreadPool::globalInstance()->waitForDone(600000);
    QTest::qWait(50);
    QCOMPARE(loaded.count(), 0);
    QCOMPARE(w_->avatar(), before);
    QCOMPARE(w_->avatar()->vertexCount(), 468);
    QVERIFY(doc()->rig() == rigBefore);
    const double changed = fc::test::fractionChanged(imgBefore, grab());
    qInfo("after cancel %.2f%% of the pixels changed", 100 * changed);
    QVERIFY2(changed < 0.01, "the view still shows the avatar that was open");
    // And the studio is free to open something else.
    QVERIFY(loadInto(w_, QString::fromStdString(builtinAvatarPath("suzanne").string())));
    QCOMPARE(w_->avatar()->vertexCount(), 2012);
  }
};

int main(int argc, char** argv) {
  VtkOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FaceClonerTest");
  if (argc == 4 && QByteArray(argv[1]) == "--crash-child") return runCrashChild(argv[2], argv[3]);
  ReliabilityTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "reliability_test.moc"
