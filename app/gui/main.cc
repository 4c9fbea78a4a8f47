// aerotri: the workstation GUI.
#include <QApplication>
#include <QMainWindow>
#include <QSurfaceFormat>

int main(int argc, char** argv) {
  // VTK's OpenGL2 backend needs a 3.2 core profile; must be set before QApplication.
  QSurfaceFormat format;
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  QSurfaceFormat::setDefaultFormat(format);
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("Aerotri"));
  QMainWindow window;
  window.setWindowTitle(QApplication::translate("MainWindow", "Aerotri"));
  window.resize(1280, 800);
  window.show();
  return app.exec();
}
