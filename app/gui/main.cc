// aerotri: the workstation GUI (DESIGN.md §7). Parses the command line, installs the
// translation and the log sink, and hands over to MainWindow (or to the automation).
#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QRegularExpression>
#include <QThreadPool>
#include <QTranslator>
#include <algorithm>
#include <cstdio>
#include <memory>

#include "app/gui/automation.h"
#include "app/gui/docks.h"
#include "app/gui/main_window.h"
#include "core/util/log.h"
#include "widgets/scene_view.h"

namespace {

// Largest window side for --size. With a 3D view in the window, Qt composites the whole
// backing store through OpenGL on every flush: 4096 x 4096 takes ~20 s and ~600 MB with Mesa's
// software renderer, 8192 x 8192 did not finish in a minute, and 20000 x 20000 (1.6 GB per copy)
// exceeds the texture size limit (GL_MAX_TEXTURE_SIZE, 16384 in llvmpipe) anyway.
constexpr int kMaxWindowSide = 4096;

// --size WIDTHxHEIGHT: positive integers, each clamped to kMaxWindowSide (with a message).
// Returns false (message printed) when the text is not a size.
bool ParseWindowSize(const QString& text, QSize* size) {
  static const QRegularExpression re(QStringLiteral("^\\s*(\\d{1,9})\\s*[xX]\\s*(\\d{1,9})\\s*$"));
  const QRegularExpressionMatch m = re.match(text);
  const int w = m.hasMatch() ? m.captured(1).toInt() : 0;
  const int h = m.hasMatch() ? m.captured(2).toInt() : 0;
  if (w <= 0 || h <= 0) {
    std::fprintf(stderr, "aerotri: %s\n",
                 QApplication::translate("main",
                                         "--size '%1' is not a window size: give WIDTHxHEIGHT in "
                                         "pixels, both at least 1, e.g. 1600x1000")
                     .arg(text.left(40))
                     .toLocal8Bit()
                     .constData());
    return false;
  }
  *size = QSize(std::min(w, kMaxWindowSide), std::min(h, kMaxWindowSide));
  if (size->width() != w || size->height() != h)
    std::fprintf(stderr, "aerotri: %s\n",
                 QApplication::translate("main",
                                         "--size %1x%2 is larger than the maximum %3x%3; using "
                                         "%4x%5")
                     .arg(w)
                     .arg(h)
                     .arg(kMaxWindowSide)
                     .arg(size->width())
                     .arg(size->height())
                     .toLocal8Bit()
                     .constData());
  return true;
}

// Qt's X11 and Wayland platforms abort inside QApplication (qFatal, SIGABRT) when there is no
// display to connect to. Say what to do instead and exit 1. The offscreen platform cannot host
// the 3D view (QOpenGLWidget), so xvfb-run is the headless way. English only: no translator can
// be installed before the application exists.
bool NoDisplay() {
  const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
  const bool needs_display =
      platform.isEmpty() || platform.startsWith("xcb") || platform.startsWith("wayland");
  return needs_display && qEnvironmentVariableIsEmpty("DISPLAY") &&
         qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

// The command-line options (constructed after the QApplication: their help is translated).
struct CommandLine {
  QCommandLineOption project{QStringLiteral("project"),
                             QApplication::translate("main", "Project file to open."),
                             QStringLiteral("file")};
  QCommandLineOption view{
      QStringLiteral("view"),
      QApplication::translate("main",
                              "View to show: image, scene, points, adjacency, pair, adjustment."),
      QStringLiteral("name")};
  QCommandLineOption shot{
      QStringLiteral("screenshot"),
      QApplication::translate("main", "Render the view into this PNG and exit."),
      QStringLiteral("file")};
  QCommandLineOption image{QStringLiteral("image"),
                           QApplication::translate("main", "Image to show in the image view."),
                           QStringLiteral("name")};
  QCommandLineOption point{
      QStringLiteral("point"),
      QApplication::translate("main", "Control point to select and centre on."),
      QStringLiteral("id")};
  QCommandLineOption lang{
      QStringLiteral("lang"),
      QApplication::translate("main",
                              "User interface language (e.g. de, en); default: system locale."),
      QStringLiteral("code")};
  QCommandLineOption size{
      QStringLiteral("size"),
      QApplication::translate("main", "Window size for screenshots, WIDTHxHEIGHT."),
      QStringLiteral("size"), QStringLiteral("1600x1000")};
  QCommandLineParser parser;

  void Process(const QApplication& app) {
    parser.setApplicationDescription(
        QApplication::translate("main", "Aerial triangulation workstation"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOptions({project, view, shot, image, point, lang, size});
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QApplication::translate("main", "Project file to open."),
                                 QStringLiteral("[project]"));
    parser.process(app);
  }
  // --project, else the first positional argument.
  QString Project() const {
    QString p = parser.value(project);
    if (p.isEmpty() && !parser.positionalArguments().isEmpty())
      p = parser.positionalArguments().front();
    return p;
  }
};

// Language: --lang, else the system locale. English is the source language (no file).
void InstallTranslators(const QLocale& locale, QTranslator& qt_translator,
                        QTranslator& translator) {
  QLocale::setDefault(locale);
  if (qt_translator.load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                         QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QApplication::installTranslator(&qt_translator);
  if (translator.load(locale, QStringLiteral("aerotri"), QStringLiteral("_"),
                      QStringLiteral(":/i18n")))
    QApplication::installTranslator(&translator);
}

// --screenshot: render the view through the automation and exit with its code.
int RunScreenshot(QApplication& app, aerotri::gui::MainWindow* window, const CommandLine& cl,
                  const QString& project) {
  if (project.isEmpty()) {
    std::fprintf(stderr, "aerotri: --screenshot needs --project\n");
    return 1;
  }
  QSize size;
  if (!ParseWindowSize(cl.parser.value(cl.size), &size)) return 1;
  window->resize(size);
  window->show();
  aerotri::gui::AutomationOptions o;
  o.project = project;
  o.view = cl.parser.value(cl.view);
  o.screenshot = cl.parser.value(cl.shot);
  o.image = cl.parser.value(cl.image);
  o.point = cl.parser.value(cl.point);
  aerotri::gui::StartAutomation(window, o);
  return app.exec();
}

// The interactive workstation, with the project, view, point and image of the command line.
int RunInteractive(QApplication& app, aerotri::gui::MainWindow* window, const CommandLine& cl,
                   const QString& project) {
  window->show();
  if (!project.isEmpty() && window->OpenProject(project)) {
    if (cl.parser.isSet(cl.view)) window->ShowView(cl.parser.value(cl.view));
    if (cl.parser.isSet(cl.point)) {
      // Same navigation as a double-click on the point in the problems dock.
      window->Navigate({"control point", cl.parser.value(cl.point).toStdString()});
      window->ShowView(QStringLiteral("image"));
    }
    if (cl.parser.isSet(cl.image))
      window->Navigate({"image", cl.parser.value(cl.image).toStdString()});
  }
  return app.exec();
}

}  // namespace

int main(int argc, char** argv) {
  if (NoDisplay()) {
    std::fprintf(stderr,
                 "aerotri: no display to open the workstation on (DISPLAY and WAYLAND_DISPLAY are "
                 "not set).\nRun it in a desktop session, or headless under an X server of its "
                 "own:\n  xvfb-run -a aerotri --project P.json --view scene --screenshot F.png\n"
                 "(QT_QPA_PLATFORM=offscreen cannot show the 3D view.) The command-line tool "
                 "aerotri-cli needs no display.\n");
    return 1;
  }
  aerotri::widgets::SetDefaultSurfaceFormatForVtk();  // before QApplication
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("Aerotri"));
  QApplication::setOrganizationName(QStringLiteral("Aerotri"));
  QApplication::setApplicationVersion(QStringLiteral(AEROTRI_VERSION));

  CommandLine cl;
  cl.Process(app);
  QTranslator qt_translator, translator;
  InstallTranslators(
      cl.parser.isSet(cl.lang) ? QLocale(cl.parser.value(cl.lang)) : QLocale::system(),
      qt_translator, translator);

  // Destroyed before the QApplication, and then the workers are waited for (see the end).
  auto window = std::make_unique<aerotri::gui::MainWindow>();
  // Core logs go to the log dock (queued: core may log from worker threads) and stderr.
  aerotri::gui::LogView* log_view = window->logView();
  aerotri::SetLogSink([log_view](aerotri::LogLevel level, const std::string& message) {
    std::fprintf(stderr, "%s\n", message.c_str());
    QMetaObject::invokeMethod(log_view, "Append", Qt::QueuedConnection,
                              Q_ARG(int, static_cast<int>(level)),
                              Q_ARG(QString, QString::fromStdString(message)));
  });

  const QString project = cl.Project();
  const int code = cl.parser.isSet(cl.shot) ? RunScreenshot(app, window.get(), cl, project)
                                            : RunInteractive(app, window.get(), cl, project);
  aerotri::SetLogSink(nullptr);
  // The window's job runners cancel their jobs and wait for none (app/gui/job_runner.h); the
  // jobs still running (an uncancellable LoadRun, a pyramid build about to notice the cancel)
  // end here, while the QApplication (fonts, the platform connection, the translators) is still
  // whole. Qt's own wait in ~QCoreApplication comes only after ~QGuiApplication has torn those
  // down, when a job that still used them could crash the process at exit.
  window.reset();
  QThreadPool::globalInstance()->waitForDone();
  return code;
}
