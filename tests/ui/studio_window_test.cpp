// The real main window under Xvfb: the default avatar is drawn textured, orbit changes the
// picture, reset-camera restores it, a bad file keeps the current avatar, language switches.
#include "core/mesh/builtin_avatars.h"
#include "gui_test_util.h"
#include "ui/studio/avatar_view.h"
#include "ui/studio/language.h"
#include "ui/studio/main_window.h"

#include <QAction>
#include <QApplication>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QDir>
#include <QTest>

#include <fstream>

using fc::ui::AvatarView;
using fc::ui::MainWindow;

class StudioWindowTest : public QObject {
  Q_OBJECT

  MainWindow* w_ = nullptr;

  QImage grab() {
    QApplication::processEvents();
    return w_->avatarView()->grabFramebuffer();
  }

 private slots:
  void initTestCase() {
    w_ = new MainWindow;
    w_->resize(1500, 950);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QSignalSpy loaded(w_, &MainWindow::avatarLoaded);
    w_->openAvatar(QString::fromStdString(fc::builtinAvatarPath().string()));
    QVERIFY(loaded.wait(20000));
  }

  void cleanupTestCase() { delete w_; }

  void defaultAvatarIsDrawnTextured() {
    QCOMPARE(w_->avatar()->vertexCount(), 468);
    const QImage img = grab();
    QVERIFY(!img.isNull());
    const double covered = fc::test::fractionDifferentFrom(img, AvatarView::backgroundColor());
    const double skin = fc::test::fractionSkinTone(img);
    qInfo("avatar covers %.1f%% of the view, skin-tone texels %.1f%%", 100 * covered, 100 * skin);
    QVERIFY2(covered > 0.15, "the avatar should cover a real part of the view");
    QVERIFY2(covered < 0.9, "the background should still show around the face");
    QVERIFY2(skin > 0.5 * covered, "most of the avatar should show the photo's skin tones (texture applied)");
  }

  void orbitChangesTheViewAndResetRestoresIt() {
    const QImage before = grab();
    AvatarView* v = w_->avatarView();
    const QPoint c = v->rect().center();
    fc::test::sendDrag(v, c, c + QPoint(220, 0));
    const QImage orbited = grab();
    const double changed = fc::test::fractionChanged(before, orbited);
    qInfo("orbit changed %.1f%% of the pixels", 100 * changed);
    QVERIFY2(changed > 0.05, "a left drag should orbit the camera");
    // The orbited avatar is still on screen (turned, not lost).
    QVERIFY(fc::test::fractionDifferentFrom(orbited, AvatarView::backgroundColor()) > 0.05);

    QAction* reset = w_->findChild<QAction*>("resetCameraAction");
    QVERIFY(reset);
    reset->trigger();
    const QImage after = grab();
    const double residual = fc::test::fractionChanged(before, after);
    qInfo("after reset %.2f%% of the pixels differ from the first view", 100 * residual);
    QVERIFY2(residual < 0.01, "reset camera should give back the frontal view");
  }

  void wheelZoomsIn() {
    const QImage before = grab();
    AvatarView* v = w_->avatarView();
    const double coveredBefore = fc::test::fractionDifferentFrom(before, AvatarView::backgroundColor());
    for (int i = 0; i < 3; ++i) {
      QWheelEvent e(QPointF(v->rect().center()), v->mapToGlobal(QPointF(v->rect().center())), QPoint(),
                    QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(v, &e);
    }
    const double coveredAfter = fc::test::fractionDifferentFrom(grab(), AvatarView::backgroundColor());
    QVERIFY2(coveredAfter > coveredBefore * 1.1, "wheel forward should zoom in");
    w_->findChild<QAction*>("resetCameraAction")->trigger();
  }

  void brokenFileKeepsCurrentAvatar() {
    const QString bad = QDir::temp().filePath("fc_broken.obj");
    std::ofstream(bad.toStdString()) << "v 0 0 0\nv 1 0 0\n";  // no faces
    QSignalSpy failed(w_, &MainWindow::avatarLoadFailed);
    w_->openAvatar(bad);
    QVERIFY(failed.wait(10000));
    QVERIFY(failed.first().at(1).toString().contains("no faces"));
    QCOMPARE(w_->avatar()->vertexCount(), 468);
    auto* box = w_->findChild<QMessageBox*>("avatarLoadErrorBox");
    QVERIFY2(box && box->isVisible(), "the error is shown to the user");
    box->close();
    QVERIFY(fc::test::fractionDifferentFrom(grab(), AvatarView::backgroundColor()) > 0.15);
  }

  void untexturedSuzanneIsDrawnInClay() {
    QSignalSpy loaded(w_, &MainWindow::avatarLoaded);
    w_->openAvatar(QString::fromStdString(fc::builtinAvatarPath("suzanne").string()));
    QVERIFY(loaded.wait(20000));
    QCOMPARE(w_->avatar()->vertexCount(), 2012);
    const QImage img = grab();
    const double covered = fc::test::fractionDifferentFrom(img, AvatarView::backgroundColor());
    qInfo("suzanne covers %.1f%%", 100 * covered);
    QVERIFY(covered > 0.1);
    // The control for the texture check above: untextured clay has no skin tones.
    QVERIFY2(fc::test::fractionSkinTone(img) < 0.1 * covered, "untextured avatars are drawn in grey clay");
  }

  void languageSwitchRetranslatesMenus() {
    fc::ui::applyLanguage("ko");
    QApplication::processEvents();
    QStringList titles;
    for (QAction* a : w_->menuBar()->actions()) titles << a->text();
    QVERIFY2(titles.join(' ').contains(QStringLiteral("파일")), qPrintable(titles.join(' ')));
    fc::ui::applyLanguage("en");
    QApplication::processEvents();
    titles.clear();
    for (QAction* a : w_->menuBar()->actions()) titles << a->text();
    QVERIFY2(titles.join(' ').contains(QStringLiteral("&File")), qPrintable(titles.join(' ')));
  }
};

int main(int argc, char** argv) {
  fc::ui::VtkOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FaceClonerTest");
  StudioWindowTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "studio_window_test.moc"
