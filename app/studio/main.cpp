// facecloner-studio: the Qt6 authoring studio. Opens the given mesh, or the built-in
// default avatar (the astronaut face) when none is given.
#include "core/mesh/builtin_avatars.h"
#include "ui/studio/language.h"
#include "ui/studio/live_workspace.h"
#include "ui/studio/main_window.h"
#include "ui/vtkqt/vtk_opengl_widget.h"

#include <QApplication>
#include <QCommandLineParser>

int main(int argc, char** argv) {
  // VTK needs a core-profile context with depth: set before the QApplication exists.
  fc::ui::VtkOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FaceCloner");
  QApplication::setApplicationName("Face Cloner Studio");
  QApplication::setApplicationVersion(FC_VERSION);
  fc::ui::applyLanguage(fc::ui::savedLanguage());

  QCommandLineParser parser;
  parser.setApplicationDescription(QApplication::translate("main", "Rig 3D avatars and drive them with your face."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("mesh", QApplication::translate("main", "Avatar mesh or rig (.json) to open (default: built-in face)."));
  QCommandLineOption noDemo("no-demo", QApplication::translate("main", "Do not start the synthetic live demo at launch."));
  QCommandLineOption demo("demo", QApplication::translate("main", "Start the synthetic live demo once the avatar is loaded."));
  parser.addOption(noDemo);
  parser.addOption(demo);
  parser.process(app);

  fc::ui::MainWindow window;
  window.show();
  const QStringList args = parser.positionalArguments();
  // With no file, the studio demonstrates itself: default avatar driven by the synthetic source.
  const bool startDemo = parser.isSet(demo) || (args.isEmpty() && !parser.isSet(noDemo));
  // After a crash the autosaved rig is offered first; the usual start follows if declined.
  const bool fileGiven = !args.isEmpty();
  window.offerRecovery([&window, startDemo, fileGiven, args] {
    if (startDemo)
      QObject::connect(&window, &fc::ui::MainWindow::avatarLoaded, &window, [&window] { window.liveWorkspace()->start(); },
                       Qt::SingleShotConnection);
    if (fileGiven && args.first().endsWith(".json", Qt::CaseInsensitive))
      window.openRig(args.first());
    else
      window.openAvatar(fileGiven ? args.first() : QString::fromStdString(fc::builtinAvatarPath().string()));
  });
  return app.exec();
}
