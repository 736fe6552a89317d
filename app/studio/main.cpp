// facecloner-studio: the Qt6 authoring studio. Opens the given mesh, or the built-in
// default avatar (the astronaut face) when none is given.
#include "core/mesh/builtin_avatars.h"
#include "ui/studio/language.h"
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
  parser.addPositionalArgument("mesh", QApplication::translate("main", "Avatar mesh to open (default: built-in face)."));
  parser.process(app);

  fc::ui::MainWindow window;
  window.show();
  const QStringList args = parser.positionalArguments();
  window.openAvatar(args.isEmpty() ? QString::fromStdString(fc::builtinAvatarPath().string()) : args.first());
  return app.exec();
}
