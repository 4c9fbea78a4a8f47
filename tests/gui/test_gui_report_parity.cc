// GUI test (QtTest, label gui, under xvfb-run): the Adjustment tab's per-image list shows the
// same numbers as report.html for the same run (issue 16: both come from
// core/pipeline/evaluation, EvaluateImages). The reference is the report.html written by
// `aerotri-cli run` (a separate process); the GUI reviews the run that command stored. Every
// cell of every row is compared as text (the report prints 3 decimals, the tab must too) and the
// tab's unrounded value must round to the report's, so a tab that rounded, ordered or counted
// differently fails.

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <memory>

#include "app/gui/adjustment_tab.h"
#include "app/gui/automation.h"
#include "app/gui/main_window.h"
#include "tests/gui/gui_test_main.h"

using namespace aerotri;

namespace {

bool RunCli(const QStringList& args, QString* error) {
  QProcess p;
  p.start(QStringLiteral(AEROTRI_CLI), args);
  if (!p.waitForFinished(300000) || p.exitCode() != 0) {
    *error = args.join(QLatin1Char(' ')) + QStringLiteral(": ") +
             QString::fromLocal8Bit(p.readAllStandardError());
    return false;
  }
  return true;
}

// The cells of the table that follows `heading` in the HTML: one string list per <tr> with <td>
// cells (the header row has <th> cells and is left out). Minimal: the report writes every tag
// in lower case, without attributes on <tr>/<td>.
std::vector<QStringList> HtmlTableAfter(const QString& html, const QString& heading) {
  std::vector<QStringList> rows;
  const qsizetype h = html.indexOf(heading);
  if (h < 0) return rows;
  const qsizetype begin = html.indexOf(QStringLiteral("<table>"), h);
  const qsizetype end = html.indexOf(QStringLiteral("</table>"), begin);
  if (begin < 0 || end < 0) return rows;
  const QString table = html.mid(begin, end - begin);
  static const QRegularExpression tr(QStringLiteral("<tr>(.*?)</tr>"));
  static const QRegularExpression td(QStringLiteral("<td>(.*?)</td>"));
  for (auto r = tr.globalMatch(table); r.hasNext();) {
    const QString row = r.next().captured(1);
    QStringList cells;
    for (auto c = td.globalMatch(row); c.hasNext();) cells << c.next().captured(1);
    if (!cells.isEmpty()) rows.push_back(cells);
  }
  return rows;
}

}  // namespace

class GuiReportParityTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir tmp_;
  std::unique_ptr<gui::MainWindow> window_;
  QString html_;

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    const QString survey = tmp_.path() + QStringLiteral("/survey");
    const QString out = tmp_.path() + QStringLiteral("/run");
    QString error;
    QVERIFY2(RunCli({QStringLiteral("synth"), QStringLiteral("--preset"), QStringLiteral("demo"),
                     QStringLiteral("--out"), survey, QStringLiteral("--scale"),
                     QStringLiteral("0.03"), QStringLiteral("--no-images")},
                    &error),
             qPrintable(error));
    const QString project = survey + QStringLiteral("/project.json");
    // Correspondences from the truth (no images needed), with outliers so that the adjustment
    // removes some observations and the "removed" column is not all zero.
    QVERIFY2(
        RunCli({QStringLiteral("run"), project, QStringLiteral("--out"), out,
                QStringLiteral("--correspondences-from-truth"), QStringLiteral("--truth-noise-px"),
                QStringLiteral("0.5"), QStringLiteral("--truth-outliers"), QStringLiteral("0.02"),
                QStringLiteral("--no-precision")},
               &error),
        qPrintable(error));
    QFile f(out + QStringLiteral("/report.html"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    html_ = QString::fromUtf8(f.readAll());
    window_ = std::make_unique<gui::MainWindow>();
    window_->SetInteractive(false);
    window_->resize(1400, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(window_->OpenProject(project, false));
    QVERIFY(QTest::qWaitFor([&] { return !window_->IsLoadingRun(); }, 120000));
    QVERIFY(window_->currentRun());
    window_->ShowView(QStringLiteral("adjustment"));
    QVERIFY(gui::WaitUntilDrawn(window_.get(), 60000));
  }

  // Image, observations, RMS, max, mean dx, mean dy, removed: row by row, worst RMS first.
  void perImageListEqualsReportHtml() {
    const std::vector<QStringList> report =
        HtmlTableAfter(html_, QStringLiteral("<h2>Per image (worst RMS first)</h2>"));
    QVERIFY(report.size() > 3);
    QTableWidget* list = window_->adjustmentTab()->imageList();
    QCOMPARE(list->columnCount(), 7);
    // The report lists at most 200 images; this block has fewer, so every row is compared.
    QVERIFY(report.size() < 200);
    QCOMPARE(size_t(list->rowCount()), report.size());
    int removed = 0, nonzero_mean = 0;
    for (int row = 0; row < list->rowCount(); ++row) {
      const QStringList& want = report[size_t(row)];
      QCOMPARE(want.size(), 7);
      for (int col = 0; col < 7; ++col) {
        const QTableWidgetItem* item = list->item(row, col);
        QVERIFY(item);
        QVERIFY2(item->text() == want[col],
                 qPrintable(QStringLiteral("row %1 col %2: tab '%3', report.html '%4'")
                                .arg(row)
                                .arg(col)
                                .arg(item->text(), want[col])));
        if (col == 0) continue;
        // The tab's unrounded value (sorting key) rounds to the report's number.
        bool ok = false;
        const double v = item->data(Qt::UserRole).toDouble(&ok);
        QVERIFY(ok);
        const double decimals = (col == 1 || col == 6) ? 0 : 3;
        QVERIFY2(std::abs(v - want[col].toDouble()) <= 0.5 * std::pow(10.0, -decimals) + 1e-12,
                 qPrintable(QStringLiteral("row %1 col %2: %3 vs %4")
                                .arg(row)
                                .arg(col)
                                .arg(v, 0, 'g', 17)
                                .arg(want[col])));
      }
      removed += want[6].toInt();
      nonzero_mean += want[4] != QStringLiteral("0.000") ? 1 : 0;
    }
    // The comparison covers real numbers: observations were removed, means are not all zero,
    // and the rows are worst RMS first.
    QVERIFY(removed > 0);
    QVERIFY(nonzero_mean > 0);
    for (size_t r = 1; r < report.size(); ++r)
      QVERIFY(report[r - 1][2].toDouble() >= report[r][2].toDouble());
  }

  // The summary tables (reprojection, check points, GCPs) against report.html's tables: the
  // tab's unrounded value rounds to the report's 4 decimals, cell by cell.
  void summaryTablesEqualReportHtml() {
    auto same = [](const QTableWidgetItem* item, const QString& html, const QString& where) {
      bool ok_tab = false, ok_html = false;
      const double v = item ? item->data(Qt::UserRole).toDouble(&ok_tab) : 0.0;
      const double h = html.toDouble(&ok_html);
      if (!ok_tab || !ok_html) {
        qWarning("%s: tab %s, report.html '%s'", qPrintable(where), ok_tab ? "number" : "none",
                 qPrintable(html));
        return false;
      }
      if (std::abs(v - h) > 0.5e-4 + 1e-12) {
        qWarning("%s: tab %.17g, report.html %s", qPrintable(where), v, qPrintable(html));
        return false;
      }
      return true;
    };
    const std::vector<QTableWidget*> tables = window_->adjustmentTab()->tables();
    QCOMPARE(tables.size(), size_t(3));
    // Reprojection: rows x, y; columns mean, std, max |.| and the RMS of the norm.
    const std::vector<QStringList> reprojection =
        HtmlTableAfter(html_, QStringLiteral("<h2>Reprojection residuals (tie points)</h2>"));
    QCOMPARE(reprojection.size(), size_t(2));
    const int html_col[] = {2, 4, 5};  // mean, std, max |.| in the report's row
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c)
        QVERIFY(same(tables[0]->item(r, c), reprojection[size_t(r)][html_col[c]],
                     QStringLiteral("reprojection %1,%2").arg(r).arg(c)));
    static const QRegularExpression rms_norm(QStringLiteral("RMS \\(norm\\): ([-0-9.]+) px"));
    const QRegularExpressionMatch m = rms_norm.match(html_);
    QVERIFY(m.hasMatch());
    QVERIFY(same(tables[0]->item(0, 3), m.captured(1), QStringLiteral("reprojection RMS")));
    // Check points and GCPs: the report's rows X, Y, Z, norm are the tab's columns; its
    // columns mean, SE, median, std, max |.|, RMS, predicted sigma the tab's rows. Cells the
    // tab leaves empty (report.json has no such number) are skipped, every other one compared.
    const QString headings[] = {
        QStringLiteral("<h2>Check points (not used in the adjustment)</h2>"),
        QStringLiteral("<h2>GCPs (re-intersected from their image "
                       "observations)</h2>")};
    int compared = 0;
    for (int k = 0; k < 2; ++k) {
      const std::vector<QStringList> control = HtmlTableAfter(html_, headings[k]);
      QCOMPARE(control.size(), size_t(4));
      QTableWidget* t = tables[size_t(k) + 1];
      for (int axis = 0; axis < 4; ++axis)
        for (int stat = 0; stat < 7; ++stat) {
          const QTableWidgetItem* item = t->item(stat, axis);
          if (!item || !item->data(Qt::UserRole).isValid()) continue;
          QVERIFY(same(item, control[size_t(axis)][stat + 2],
                       QStringLiteral("%1 axis %2 stat %3").arg(k).arg(axis).arg(stat)));
          ++compared;
        }
    }
    QVERIFY(compared >= 30);  // 2 tables of 4 x 7 cells, some empty
  }

  void cleanupTestCase() { window_.reset(); }
};

int main(int argc, char** argv) {
  return aerotri::test::RunGuiTest<GuiReportParityTest>(argc, argv, "AerotriGuiReportParityTest");
}

#include "test_gui_report_parity.moc"
