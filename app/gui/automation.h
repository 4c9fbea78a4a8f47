#pragma once
// Automation: `aerotri --project P --view image|scene|points --screenshot F.png
// [--image NAME --point ID]` opens the project, shows one view, waits until it is fully drawn
// (all visible image tiles loaded, DEM loaded), saves a screenshot of the window and quits.
// Used for review and by the GUI tests.

#include <QString>

namespace aerotri {
namespace gui {

class MainWindow;

struct AutomationOptions {
  QString project;     // project file
  QString view;        // "image" | "scene" | "points" | "graph" (= "adjacency") | "pair" |
                       // "adjustment" (the review views show the project's latest stored run)
  QString screenshot;  // PNG to write
  QString image;       // image to show (image view); default: best image for the point, or first
  QString point;       // control point to select; the view centres on its suggestion
  int timeout_ms = 120000;  // give up (exit code 2) after this long
};

// Starts the automation on the event loop; it calls QCoreApplication::exit(code) when done:
// 0 written, 1 user-input problem (project cannot be opened, unknown view/image/point; or the
// view shows an error tile for an unreadable image: then the screenshot is written first),
// 2 internal problem (timeout, cannot write the file). Messages go to stderr.
void StartAutomation(MainWindow* window, const AutomationOptions& options);

// Waits (spinning the event loop) until the current view is completely drawn. Returns false
// on timeout. Shared with the GUI tests.
bool WaitUntilDrawn(MainWindow* window, int timeout_ms);

}  // namespace gui
}  // namespace aerotri
