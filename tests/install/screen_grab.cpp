// fc_screen_grab: grabs the whole X screen until it shows the avatar, for the install test
// (tests/install/check_install.sh), which starts the *installed* studio as a separate
// process and so cannot read its view's framebuffer as the tests in tests/ui do.
//   fc_screen_grab <out.png> <min skin fraction> <timeout s>
// Exit 0 once the skin-tone fraction of the screen (tests/ui/gui_test_util.h) reaches the
// minimum, 1 at the timeout; the last grab is written to <out.png> either way.
#include "tests/ui/gui_test_util.h"

#include <QGuiApplication>
#include <QElapsedTimer>
#include <QPixmap>
#include <QScreen>
#include <QThread>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: fc_screen_grab <out.png> <min skin fraction> <timeout s>\n");
    return 2;
  }
  QGuiApplication app(argc, argv);
  const double minSkin = std::atof(argv[2]);
  const qint64 timeoutMs = qint64(std::atof(argv[3]) * 1000);
  QScreen* screen = QGuiApplication::primaryScreen();
  if (!screen) {
    std::fprintf(stderr, "fc_screen_grab: no screen\n");
    return 1;
  }
  QElapsedTimer clock;
  clock.start();
  QImage img;
  double skin = 0;
  for (;;) {
    img = screen->grabWindow(0).toImage();  // window 0: the root window, all that is shown
    skin = fc::test::fractionSkinTone(img);
    if (skin >= minSkin || clock.elapsed() > timeoutMs) break;
    QThread::msleep(250);
  }
  img.save(QString::fromLocal8Bit(argv[1]));
  std::printf("screen %dx%d, skin-tone fraction %.4f after %.1f s\n", img.width(), img.height(), skin,
              clock.elapsed() / 1000.0);
  return skin >= minSkin ? 0 : 1;
}
