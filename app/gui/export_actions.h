#pragma once
// Export menu (issue #8 §5): the run under review as report.html / report.pdf / report.json,
// adjusted poses as CSV in the project CRS (omega/phi/kappa or roll/pitch/heading), the sparse
// cloud as PLY and a COLMAP text model. Poses, PLY and COLMAP go through core/pipeline/export.h;
// the report pages are built here from the stored report.json and the review plots (the HTML
// inlines them as SVG, the PDF — QPdfWriter through QTextDocument — embeds them as images).

#include <QString>

#include "core/pipeline/run_store.h"

class QMenu;

namespace aerotri {
namespace gui {

class AdjustmentTab;
class MainWindow;

enum class ExportKind {
  kReportHtml,
  kReportPdf,
  kReportJson,
  kPosesOpk,
  kPosesRpy,
  kPly,
  kColmap,  // `path` is a directory
};

// Writes one export of `run`. `plots`: the adjustment tab whose plots go into the report
// (may be null: no plots). Returns an empty string on success, else the error message.
QString ExportRun(const pipeline::StoredRun& run, ExportKind kind, const QString& path,
                  const AdjustmentTab* plots);

// The report as a self-contained HTML page. svg_plots: inline SVG (file), else <img> tags
// referring to "plot<k>.png" resources (QTextDocument for the PDF).
QString ReportHtml(const pipeline::StoredRun& run, const AdjustmentTab* plots, bool svg_plots);

// Adds the export actions to `menu`; they act on the window's current run.
void AddExportActions(MainWindow* window, QMenu* menu);

}  // namespace gui
}  // namespace aerotri
