// The studio's way out for takes (issue 18) under Xvfb: File ▸ Export Take As… and Live ▸
// Stream to VMC Receiver are in their menus; a recorded take exports to each format (bad names
// and unwritable folders are refused with nothing written, the studio keeps running); with
// streaming on, a liblo server on loopback receives the played take as VMC bundles, and a
// receiver host that does not resolve is refused with a message.
#include "core/mesh/builtin_avatars.h"
#include "gui_test_util.h"
#include "ui/studio/live_session.h"
#include "ui/studio/live_workspace.h"
#include "ui/studio/main_window.h"
#include "ui/studio/take_export_actions.h"
#include "ui/vtkqt/vtk_opengl_widget.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QLabel>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTest>

#include <lo/lo.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace fc;
using namespace fc::ui;

namespace {

std::atomic<int> applies{0}, heads{0};

int onVmc(const char* path, const char*, lo_arg**, int, lo_message, void*) {
  const std::string p = path;
  if (p == "/VMC/Ext/Blend/Apply") ++applies;
  if (p == "/VMC/Ext/Bone/Pos") ++heads;
  return 0;
}

bool menuHas(QMainWindow* w, const QString& actionName) {
  for (QAction* m : w->menuBar()->actions())
    if (m->menu())
      for (QAction* a : m->menu()->actions())
        if (a->objectName() == actionName) return true;
  return false;
}

}  // namespace

class TakeExportTest : public QObject {
  Q_OBJECT
  MainWindow* w_ = nullptr;

 private slots:
  void initTestCase() {
    w_ = new MainWindow;
    w_->setProperty("fcNeverAsk", true);
    w_->resize(1400, 900);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QSignalSpy loaded(w_, &MainWindow::avatarLoaded);
    w_->openAvatar(QString::fromStdString(builtinAvatarPath().string()));
    QVERIFY(loaded.wait(30000));
    // A short take from the built-in synthetic performer.
    LiveWorkspace* live = w_->liveWorkspace();
    live->session()->setRecording(true);
    QVERIFY(live->start());
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 60000 && live->session()->take().frames.size() < 40) QTest::qWait(50);
    live->session()->setRecording(false);
    live->stop();
    QVERIFY(live->session()->take().frames.size() >= 40);
  }
  void cleanupTestCase() { delete w_; }

  void actionsAreInTheirMenus() {
    QVERIFY(menuHas(w_, "exportTakeAction"));
    QVERIFY(menuHas(w_, "vmcStreamAction"));
    QVERIFY(menuHas(w_, "vmcReceiverAction"));
  }

  void exportsEveryFormatAndRefusesBadTargets() {
    TakeExportActions* x = w_->liveWorkspace()->exporter();
    QDir dir(QDir::temp().filePath("fc_studio_export"));
    dir.removeRecursively();
    QVERIFY(QDir().mkpath(dir.path()));
    for (const char* name : {"take.glb", "take.pc2", "take.bvh", "take.csv"}) {
      try {
        x->exportTo(dir.filePath(name));
      } catch (const std::exception& e) {
        QFAIL(e.what());
      }
      QVERIFY2(QFileInfo(dir.filePath(name)).size() > 100, name);
    }
    QVERIFY(QFileInfo::exists(dir.filePath("take.obj")));  // the PC2's rest mesh
    std::ifstream glb(dir.filePath("take.glb").toStdString(), std::ios::binary);
    char magic[4] = {};
    glb.read(magic, 4);
    QCOMPARE(std::string(magic, 4), std::string("glTF"));
    // Nothing but the files asked for: no scratch folder left behind.
    QCOMPARE(dir.entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden).size(), 5);

    bool refused = false;
    try {
      x->exportTo(dir.filePath("take.fbx"));
    } catch (const std::exception&) {
      refused = true;
    }
    QVERIFY(refused);
    QVERIFY(QDir().mkpath(dir.filePath("ro")));
    QFile::setPermissions(dir.filePath("ro"), QFileDevice::ReadOwner | QFileDevice::ExeOwner);
    refused = false;
    try {
      x->exportTo(dir.filePath("ro/take.glb"));
    } catch (const std::exception&) {
      refused = true;
    }
    QFile::setPermissions(dir.filePath("ro"), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    if (getuid() != 0) {
      QVERIFY(refused);
      QVERIFY(QDir(dir.filePath("ro")).isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden));
    }
    QVERIFY(w_->isVisible());
    dir.removeRecursively();
  }

  void streamsThePlayedTakeToAVmcReceiver() {
    lo_server_thread st = lo_server_thread_new_with_proto(nullptr, LO_UDP, nullptr);
    QVERIFY(st);
    lo_server_thread_add_method(st, nullptr, nullptr, onVmc, nullptr);
    lo_server_thread_start(st);
    const int port = lo_server_thread_get_port(st);
    TakeExportActions* x = w_->liveWorkspace()->exporter();
    TakeExportActions::setVmcTarget(QStringLiteral("127.0.0.1:%1").arg(port));
    x->streamAction()->setChecked(true);
    QVERIFY(x->streaming());
    auto* indicator = w_->findChild<QLabel*>("vmcIndicator");
    QVERIFY(indicator && indicator->isVisible());
    QVERIFY(indicator->text().contains(QString::number(port)));

    LiveSession* s = w_->liveWorkspace()->session();
    int shown = 0;
    auto c = connect(s, &LiveSession::frameReady, this, [&](std::shared_ptr<const ClonedFrame>) { ++shown; });
    QSignalSpy done(s, &LiveSession::finished);
    QVERIFY(s->playTake());
    QVERIFY(done.wait(60000));
    disconnect(c);
    QTest::qWait(300);
    x->streamAction()->setChecked(false);
    QVERIFY(!x->streaming());
    lo_server_thread_stop(st);
    lo_server_thread_free(st);
    qInfo("%d frames shown, %d VMC frames received", shown, applies.load());
    QVERIFY(shown > 10);
    // Every shown frame is posted; one may be replaced by the next before it leaves.
    QVERIFY(applies >= shown * 9 / 10);
    QCOMPARE(heads.load(), applies.load());

    QStringList errors;
    auto e = connect(w_->liveWorkspace(), &LiveWorkspace::errorOccurred, this, [&](const QString& m) { errors << m; });
    TakeExportActions::setVmcTarget("no-such-host.invalid:39539");
    x->streamAction()->setChecked(true);
    QVERIFY(!x->streaming());
    QVERIFY(!x->streamAction()->isChecked());
    QVERIFY(!errors.isEmpty() && errors.back().contains("does not resolve"));
    disconnect(e);
    TakeExportActions::setVmcTarget("127.0.0.1:39539");
  }
};

int main(int argc, char** argv) {
  VtkOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FaceClonerTest");
  TakeExportTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "take_export_test.moc"
