#include "app/gui/export_actions.h"

#include <QAction>
#include <QApplication>
#include <QCoreApplication>
#include <QFileDialog>
#include <QImage>
#include <QMenu>
#include <QMessageBox>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QTextDocument>
#include <QUrl>
#include <cmath>
#include <filesystem>

#include "app/gui/adjustment_tab.h"
#include "app/gui/main_window.h"
#include "core/pipeline/export.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"
#include "core/util/log.h"
#include "widgets/plot_view.h"

namespace aerotri::gui {
namespace {

using json = nlohmann::ordered_json;

QString Q(const std::string& s) {
  return QString::fromStdString(s);
}
QString Esc(const QString& s) {
  return s.toHtmlEscaped();
}

QString Num(const json& j, const std::string& pointer, int decimals = 4) {
  const json::json_pointer p(pointer);
  if (!j.contains(p)) return QStringLiteral("&ndash;");
  const json& v = j.at(p);
  if (v.is_number_integer()) return QString::number(v.get<long long>());
  if (v.is_number()) return QString::number(v.get<double>(), 'f', decimals);
  if (v.is_string()) return Esc(Q(v.get<std::string>()));
  if (v.is_array()) {
    QStringList parts;
    for (const auto& x : v)
      parts << (x.is_number() ? QString::number(x.get<double>(), 'f', decimals) : Esc(Q(x.dump())));
    return QStringLiteral("[") + parts.join(QStringLiteral(", ")) + QStringLiteral("]");
  }
  return QStringLiteral("&ndash;");
}

QString ControlHtml(const json& r, const std::string& obj) {
  QString s =
      QStringLiteral(
          "<table><tr><th></th><th>%1</th><th>%2</th><th>%3</th><th>%4</th><th>%5</th></tr>")
          .arg(MainWindow::tr("mean"), MainWindow::tr("median"), MainWindow::tr("std"),
               MainWindow::tr("max"), MainWindow::tr("RMS"));
  const char* rows[] = {"x", "y", "z", "norm"};
  const QString names[] = {MainWindow::tr("X [m]"), MainWindow::tr("Y [m]"),
                           MainWindow::tr("Z [m]"), MainWindow::tr("norm [m]")};
  for (int i = 0; i < 4; ++i) {
    s += QStringLiteral("<tr><td>%1</td>").arg(names[i]);
    for (const char* c : {"mean", "median", "std", "max", "rms"}) {
      const bool exists = i == 3 ? std::string(c) != "std" : std::string(c) != "rms";
      s += QStringLiteral("<td>%1</td>")
               .arg(exists ? Num(r, obj + "/" + rows[i] + "/" + c) : QString());
    }
    s += QStringLiteral("</tr>");
  }
  s += QStringLiteral("</table><p>%1 %2</p>").arg(MainWindow::tr("Count:"), Num(r, obj + "/count"));
  return s;
}

}  // namespace

QString ReportHtml(const pipeline::StoredRun& run, const AdjustmentTab* plots, bool svg_plots) {
  const json& r = run.report;
  QString s;
  s += QStringLiteral(
           "<!DOCTYPE html><html><head><meta charset='utf-8'><title>%1</title><style>"
           "body{font-family:sans-serif;margin:2em;max-width:1200px}table{border-collapse:collapse;"
           "margin:.5em 0}td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}"
           "th{background:#eee}td:first-child{text-align:left}svg,img{margin:4px;border:1px solid "
           "#eee}</style></head><body>")
           .arg(MainWindow::tr("Aerotri run report"));
  s += QStringLiteral("<h1>%1</h1>").arg(MainWindow::tr("Aerotri run report"));
  s += QStringLiteral("<p>%1</p>")
           .arg(MainWindow::tr("Run %1, %2; project %3; %4 images; matcher %5; scene %6.")
                    .arg(run.info.id)
                    .arg(Esc(Q(run.info.created)), Esc(Q(run.info.project)))
                    .arg(run.info.images)
                    .arg(Esc(Q(run.info.matcher)), Esc(Q(run.info.scene))));
  if (run.info.matching_from_truth)
    s += QStringLiteral("<p><b>%1</b></p>")
             .arg(MainWindow::tr("Test-only correspondences synthesized from the ground truth."));
  s += QStringLiteral("<h2>%1</h2><table>").arg(MainWindow::tr("Summary"));
  const std::pair<QString, std::string> rows[] = {
      {MainWindow::tr("correspondences (all)"), "/matching/correspondences_all"},
      {MainWindow::tr("correspondences (verified)"), "/matching/correspondences_verified"},
      {MainWindow::tr("view pairs"), "/view_selection/pairs"},
      {MainWindow::tr("prediction error before / px (median)"),
       "/matching/prediction_error_px/before_median"},
      {MainWindow::tr("prediction error after / px (median)"),
       "/matching/prediction_error_px/after_median"},
      {MainWindow::tr("mean observations per point"), "/matching/mean_observations_per_point"},
      {MainWindow::tr("iterations"), "/adjustment/iterations"},
      {MainWindow::tr("points"), "/adjustment/points"},
      {MainWindow::tr("observations"), "/adjustment/observations"},
      {MainWindow::tr("outliers removed"), "/adjustment/outliers_removed"},
      {MainWindow::tr("GPS bias [m]"), "/adjustment/gps_bias_m"},
      {MainWindow::tr("lever arm [m]"), "/adjustment/lever_arm_m"},
      {MainWindow::tr("boresight [°]"), "/adjustment/boresight_deg"},
      {MainWindow::tr("total time [s]"), "/timings_s/total"}};
  for (const auto& [name, ptr] : rows)
    s += QStringLiteral("<tr><td>%1</td><td>%2</td></tr>").arg(name, Num(r, ptr));
  s += QStringLiteral("</table>");
  s += QStringLiteral("<h2>%1</h2><table><tr><th></th><th>%2</th><th>%3</th><th>%4</th></tr>")
           .arg(MainWindow::tr("Reprojection residuals [px]"), MainWindow::tr("mean"),
                MainWindow::tr("std"), MainWindow::tr("max"));
  for (const char* c : {"x", "y"})
    s += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td></tr>")
             .arg(QLatin1String(c))
             .arg(Num(r, std::string("/adjustment/reprojection_px/") + c + "/mean"),
                  Num(r, std::string("/adjustment/reprojection_px/") + c + "/std"),
                  Num(r, std::string("/adjustment/reprojection_px/") + c + "/max"));
  s += QStringLiteral("</table><p>RMS %1 px</p>").arg(Num(r, "/adjustment/reprojection_px/rms"));
  s += QStringLiteral("<h2>%1</h2>").arg(MainWindow::tr("Check points")) +
       ControlHtml(r, "/adjustment/check_points");
  s += QStringLiteral("<h2>%1</h2>").arg(MainWindow::tr("GCPs")) +
       ControlHtml(r, "/adjustment/gcps");
  // Per-point errors.
  s += QStringLiteral(
           "<h2>%1</h2><table><tr><th>%2</th><th>%3</th><th>%4</th><th>dX</th>"
           "<th>dY</th><th>dZ</th></tr>")
           .arg(MainWindow::tr("Control point errors [m]"), MainWindow::tr("id"),
                MainWindow::tr("kind"), MainWindow::tr("observations"));
  for (const auto* list : {&run.check_points, &run.gcps})
    for (const auto& e : *list)
      s += QStringLiteral(
               "<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td><td>%5</td><td>%6</td></tr>")
               .arg(Esc(Q(e.id)), e.kind == adjust::PointKind::kGcp ? MainWindow::tr("GCP")
                                                                    : MainWindow::tr("CP"))
               .arg(e.observations)
               .arg(e.error.x(), 0, 'f', 4)
               .arg(e.error.y(), 0, 'f', 4)
               .arg(e.error.z(), 0, 'f', 4);
  s += QStringLiteral("</table>");
  if (r.contains("ground_truth"))
    s += QStringLiteral(
             "<h2>%1</h2><table><tr><td>%2</td><td>%3</td></tr><tr><td>%4</td><td>%5</td>"
             "</tr><tr><td>%6</td><td>%7</td></tr></table>")
             .arg(MainWindow::tr("Ground truth"), MainWindow::tr("camera position RMSE [m]"),
                  Num(r, "/ground_truth/camera_position_rmse_m"),
                  MainWindow::tr("camera rotation RMSE [°]"),
                  Num(r, "/ground_truth/camera_rotation_rmse_deg", 5),
                  MainWindow::tr("point RMSE [m]"), Num(r, "/ground_truth/point_rmse_m"));
  if (plots) {
    s += QStringLiteral("<h2>%1</h2><p>").arg(MainWindow::tr("Plots"));
    for (size_t k = 0; k < plots->plots().size(); ++k) {
      if (svg_plots) {
        QString svg = widgets::PlotToSvg(plots->plots()[k]->plot(), 560, 400);
        svg.remove(0, svg.indexOf(QStringLiteral("<svg")));  // drop the XML declaration
        s += svg;
      } else {
        s += QStringLiteral("<img src='plot%1.png' width='330'>").arg(k);
        if (k % 2 == 1) s += QStringLiteral("<br>");
      }
    }
    s += QStringLiteral("</p>");
  }
  s += QStringLiteral("</body></html>\n");
  return s;
}

QString ExportRun(const pipeline::StoredRun& run, ExportKind kind, const QString& path,
                  const AdjustmentTab* plots) {
  try {
    const std::filesystem::path file = path.toStdString();
    switch (kind) {
      case ExportKind::kReportHtml:
        pipeline::WriteTextFile(file, ReportHtml(run, plots, true).toStdString());
        break;
      case ExportKind::kReportJson:
        pipeline::WriteTextFile(file, run.report.dump(2) + "\n");
        break;
      case ExportKind::kReportPdf: {
        QTextDocument doc;
        if (plots)
          for (size_t k = 0; k < plots->plots().size(); ++k) {
            QImage img(1200, 860, QImage::Format_RGB32);
            img.fill(Qt::white);
            QPainter p(&img);
            widgets::PaintPlot(p, plots->plots()[k]->plot(), QRectF(0, 0, 1200, 860));
            p.end();
            doc.addResource(QTextDocument::ImageResource, QUrl(QStringLiteral("plot%1.png").arg(k)),
                            img);
          }
        doc.setHtml(ReportHtml(run, plots, false));
        // Atomic like every other export: the PDF goes to a temporary file next to the target
        // (closed when the writer goes out of scope) and replaces it only when complete.
        AtomicFileReplacement replacement(file, ".pdf");
        {
          QPdfWriter pdf(QString::fromStdString(replacement.temp_path().string()));
          pdf.setPageSize(QPageSize(QPageSize::A4));
          pdf.setTitle(MainWindow::tr("Aerotri run report"));
          pdf.setResolution(150);
          doc.print(&pdf);
        }
        if (std::error_code ec; std::filesystem::file_size(replacement.temp_path(), ec) == 0 || ec)
          throw InputError(Location{file.string(), 0, ""}, "cannot write the file");
        replacement.Commit();
        break;
      }
      case ExportKind::kPosesOpk:
        pipeline::WriteTextFile(
            file, pipeline::AdjustedPosesCsv(run, pipeline::PoseAttitude::kOmegaPhiKappa));
        break;
      case ExportKind::kPosesRpy:
        pipeline::WriteTextFile(
            file, pipeline::AdjustedPosesCsv(run, pipeline::PoseAttitude::kRollPitchHeading));
        break;
      case ExportKind::kPly:
        pipeline::WriteTextFile(file, pipeline::SparseCloudPly(run));
        break;
      case ExportKind::kColmap:
        pipeline::WriteColmapModel(run, file);
        break;
    }
  } catch (const std::exception& e) {
    return Q(e.what());
  }
  return {};
}

void AddExportActions(MainWindow* w, QMenu* menu) {
  struct Item {
    QString text;
    ExportKind kind;
    QString file;    // default name
    QString filter;  // empty: a directory
  };
  const Item items[] = {
      {MainWindow::tr("Report as &HTML..."), ExportKind::kReportHtml, QStringLiteral("report.html"),
       MainWindow::tr("HTML (*.html)")},
      {MainWindow::tr("Report as &PDF..."), ExportKind::kReportPdf, QStringLiteral("report.pdf"),
       MainWindow::tr("PDF (*.pdf)")},
      {MainWindow::tr("Report as &JSON..."), ExportKind::kReportJson, QStringLiteral("report.json"),
       MainWindow::tr("JSON (*.json)")},
      {MainWindow::tr("Adjusted poses CSV (&omega, phi, kappa)..."), ExportKind::kPosesOpk,
       QStringLiteral("poses_opk.csv"), MainWindow::tr("CSV (*.csv)")},
      {MainWindow::tr("Adjusted poses CSV (&roll, pitch, heading)..."), ExportKind::kPosesRpy,
       QStringLiteral("poses_rpy.csv"), MainWindow::tr("CSV (*.csv)")},
      {MainWindow::tr("Sparse cloud as P&LY..."), ExportKind::kPly, QStringLiteral("sparse.ply"),
       MainWindow::tr("PLY (*.ply)")},
      {MainWindow::tr("&COLMAP text model..."), ExportKind::kColmap, QString(), QString()},
  };
  for (const Item& it : items) {
    QAction* a = menu->addAction(it.text, w, [w, it] {
      const auto run = w->currentRun();
      if (!run) {
        QMessageBox::information(w, MainWindow::tr("Export"),
                                 MainWindow::tr("No run to export: run the pipeline first."));
        return;
      }
      const QString path =
          it.filter.isEmpty()
              ? QFileDialog::getExistingDirectory(w, MainWindow::tr("COLMAP model folder"))
              : QFileDialog::getSaveFileName(w, MainWindow::tr("Export"), it.file, it.filter);
      if (path.isEmpty()) return;
      const QString error = ExportRun(*run, it.kind, path, w->adjustmentTab());
      if (!error.isEmpty()) {
        LogError(error.toStdString());
        QMessageBox::warning(w, MainWindow::tr("Export failed"), error);
      } else {
        LogInfo("exported " + path.toStdString());
      }
    });
    a->setEnabled(true);
  }
}

}  // namespace aerotri::gui
