// The Live workspace under Xvfb: the built-in synthetic source drives the avatar; frames are
// processed, the pose read-out follows the scripted head, the avatar's pixels change with the
// expression, and a recorded take plays back identically.
#include "core/mesh/builtin_avatars.h"
#include "gui_test_util.h"
#include "ui/studio/live_panel.h"
#include "ui/studio/live_session.h"
#include "ui/studio/live_workspace.h"
#include "ui/studio/main_window.h"
#include "ui/studio/rig_view.h"
#include "ui/studio/take.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

using namespace fc;
using namespace fc::ui;

class LivePreviewTest : public QObject {
  Q_OBJECT
  MainWindow* w_ = nullptr;

 private slots:
  void initTestCase() {
    w_ = new MainWindow;
    w_->setProperty("fcNeverAsk", true);
    w_->resize(1500, 950);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QSignalSpy loaded(w_, &MainWindow::avatarLoaded);
    w_->openAvatar(QString::fromStdString(builtinAvatarPath().string()));
    QVERIFY(loaded.wait(30000));
  }
  void cleanupTestCase() { delete w_; }

  void syntheticSourceDrivesTheAvatar() {
    LiveWorkspace* live = w_->liveWorkspace();
    QStringList errors;
    connect(live, &LiveWorkspace::errorOccurred, this, [&](const QString& m) { errors << m; });
    std::vector<std::shared_ptr<const ClonedFrame>> frames;
    connect(live->session(), &LiveSession::frameReady, this,
            [&](std::shared_ptr<const ClonedFrame> f) { frames.push_back(std::move(f)); });
    const QImage rest = w_->rigView()->grabFramebuffer();
    live->session()->setRecording(true);
    QVERIFY(live->start());
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 60000 && errors.isEmpty() && (frames.empty() || frames.back()->index < 200)) QTest::qWait(50);
    QVERIFY2(errors.isEmpty(), qPrintable(errors.join("; ")));
    qInfo("%zu frames shown in %.1f s (%.1f fps shown, pipeline latency %.1f ms)", frames.size(), t.elapsed() / 1000.0,
          live->session()->fps(), live->session()->latencyMs());
    QVERIFY(frames.size() > 20);
    // Pose read-out close to the truth: the demo turns to +20° yaw near frame 120.
    double maxYaw = 0;
    int tracked = 0;
    for (const auto& f : frames) {
      maxYaw = std::max(maxYaw, std::abs(f->pose.euler().yaw));
      tracked += f->status == CloneStatus::Tracking;
    }
    qInfo("tracked %d of %zu frames; largest |yaw| read %.1f° (script: 20°)", tracked, frames.size(), maxYaw);
    QVERIFY(tracked > int(frames.size()) / 2);
    QVERIFY(maxYaw > 10 && maxYaw < 30);
    const QImage driven = w_->rigView()->grabFramebuffer();
    QVERIFY2(fc::test::fractionChanged(rest, driven) > 0.01, "the avatar moves with the performer");
    live->session()->setRecording(false);
    const Take take = live->session()->take();
    live->stop();
    QVERIFY(take.frames.size() > 10);

    // The take round-trips through its file and plays back the recorded numbers.
    const QString path = QDir::temp().filePath("fc_live_take.json");
    writeTake(take, path);
    const Take back = readTake(path);
    QCOMPARE(back.frames.size(), take.frames.size());
    std::vector<std::shared_ptr<const ClonedFrame>> played;
    connect(live->session(), &LiveSession::frameReady, this,
            [&](std::shared_ptr<const ClonedFrame> f) { played.push_back(std::move(f)); });
    live->session()->setTake(back);
    QSignalSpy done(live->session(), &LiveSession::finished);
    QVERIFY(live->session()->playTake());
    QVERIFY(done.wait(60000));
    QCOMPARE(played.size(), take.frames.size());
    double maxDiff = 0;
    for (size_t i = 0; i < played.size(); ++i)
      maxDiff = std::max(maxDiff, double((played[i]->avatarDisplacements - take.frames[i].displacements).cwiseAbs().maxCoeff()));
    QVERIFY2(maxDiff < 1e-4, "playback re-applies the recorded displacements");
  }
};

int main(int argc, char** argv) {
  VtkOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FaceClonerTest");
  LivePreviewTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "live_preview_test.moc"
