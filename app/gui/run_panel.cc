#include "app/gui/run_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <set>

#include "app/gui/document.h"
#include "app/gui/job_runner.h"
#include "app/gui/problem_text.h"
#include "core/pipeline/checks.h"
#include "core/pipeline/run.h"
#include "core/pipeline/run_store.h"
#include "core/pipeline/settings.h"
#include "core/project/option_schema.h"
#include "core/store/workspace.h"
#include "core/store/workspace_lock.h"
#include "core/util/error.h"
#include "core/util/log.h"
#include "core/util/progress.h"

namespace aerotri::gui {
namespace {

using json = nlohmann::ordered_json;

// The errors that stop a run, translated, for the panel's message ("" when none).
QString BlockingProblems(const Project& project, const pipeline::RunOptions& options) {
  pipeline::GateOptions gate;
  gate.run = &options;
  QStringList lines;
  for (const Problem& p : pipeline::ProjectProblems(project, gate))
    if (pipeline::Blocks(p, pipeline::GateFor::kRun))
      lines << ProblemKind(p.kind) +
                   (p.id.empty() ? QString() : " '" + QString::fromStdString(p.id) + "'") + ": " +
                   ProblemMessage(p);
  if (lines.isEmpty()) return {};
  const qsizetype n = lines.size();
  if (n > 10) lines = lines.mid(0, 10) << QStringLiteral("...");
  return QCoreApplication::translate(
             "aerotri::gui::RunPanel",
             "Not run: %n error(s) in the project (the Problems dock lists them):", "", int(n)) +
         "\n" + lines.join("\n");
}

QString Q(const std::string& s) {
  return QString::fromStdString(s);
}

// The stage table's names, translated (a stage added to the table without a title here is a
// -Wswitch error).
QString StageTitle(pipeline::Stage stage) {
  switch (stage) {
    case pipeline::Stage::kFeatures:
      return RunPanel::tr("Features");
    case pipeline::Stage::kScene:
      return RunPanel::tr("Scene");
    case pipeline::Stage::kViewSelection:
      return RunPanel::tr("View selection");
    case pipeline::Stage::kMatching:
      return RunPanel::tr("Matching");
    case pipeline::Stage::kTriangulation:
      return RunPanel::tr("Triangulation");
    case pipeline::Stage::kAdjustment:
      return RunPanel::tr("Adjustment");
    case pipeline::Stage::kReport:
      return RunPanel::tr("Report");
  }
  return {};
}

QString FormatEta(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return QString();
  const int s = int(std::lround(seconds));
  if (s >= 3600)
    return QStringLiteral("%1:%2:%3")
        .arg(s / 3600)
        .arg(s / 60 % 60, 2, 10, QLatin1Char('0'))
        .arg(s % 60, 2, 10, QLatin1Char('0'));
  return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

// The field of the run schema a control edits (InternalError for a key the schema lacks: the
// form and the schema must agree).
const schema::Field<pipeline::RunOptions>& FieldOf(const std::string& key) {
  const auto* f = pipeline::RunSchema().Find(key);
  if (!f) throw InternalError("run panel: no settings key '" + key + "'");
  return *f;
}

json::json_pointer PointerOf(const std::string& key) {
  std::string p = "/" + key;
  std::replace(p.begin(), p.end(), '.', '/');
  return json::json_pointer(p);
}

// The text of a value in the line edits of the "all settings" group ("" = null).
QString TextOf(const json& v) {
  if (v.is_null()) return {};
  if (v.is_string()) return Q(v.get<std::string>());
  if (v.is_array()) {
    QStringList parts;
    for (const auto& x : v) parts << Q(x.dump());
    return parts.join(QStringLiteral(", "));
  }
  return Q(v.dump());
}

}  // namespace

void RunPanel::AddBinding(QWidget* widget, const std::string& key,
                          std::function<void(const json&)> load, std::function<void(json&)> store) {
  widget->setObjectName(Q(key));
  bindings_.push_back({key, std::move(load), std::move(store)});
}

QCheckBox* RunPanel::BindCheck(QCheckBox* box, const std::string& key) {
  (void)FieldOf(key);
  const auto p = PointerOf(key);
  AddBinding(
      box, key,
      [box, p](const json& j) {
        box->setChecked(j.contains(p) && j.at(p).is_boolean() && j.at(p).get<bool>());
      },
      [box, p](json& j) { j[p] = box->isChecked(); });
  connect(box, &QCheckBox::toggled, this, [this] { StoreForm(); });
  return box;
}

QDoubleSpinBox* RunPanel::BindDouble(const std::string& key, int decimals, const QString& suffix,
                                     const QString& special) {
  const auto& f = FieldOf(key);
  const bool vector3 = f.kind == schema::Kind::kVector3 || f.kind == schema::Kind::kOptionalVector3;
  const bool nullable = f.kind == schema::Kind::kOptionalVector3;  // the minimum means null
  auto* spin = new QDoubleSpinBox;
  // The schema's range; sigmas and sizes without one are >= 0.
  spin->setRange(std::isfinite(f.min) ? f.min : 0.0, std::isfinite(f.max) ? f.max : 1e6);
  spin->setDecimals(decimals);
  spin->setSingleStep(std::pow(10.0, 1 - decimals));
  if (!suffix.isEmpty()) spin->setSuffix(QStringLiteral(" ") + suffix);
  if (!special.isEmpty()) spin->setSpecialValueText(special);
  spin->setKeyboardTracking(false);
  const auto p = PointerOf(key);
  AddBinding(
      spin, key,
      [spin, p, vector3](const json& j) {
        double value = spin->minimum();
        if (j.contains(p)) {
          const json& x = j.at(p);
          if (vector3 && x.is_array() && !x.empty() && x[0].is_number())
            value = x[0].get<double>();
          else if (x.is_number())
            value = x.get<double>();
        }
        spin->setValue(value);
      },
      [spin, p, vector3, nullable](json& j) {
        const double value = spin->value();
        if (nullable && value <= spin->minimum())
          j[p] = nullptr;
        else if (vector3)
          j[p] = json::array({value, value, value});
        else
          j[p] = value;
      });
  connect(spin, &QDoubleSpinBox::valueChanged, this, [this] { StoreForm(); });
  return spin;
}

QSpinBox* RunPanel::BindInt(const std::string& key) {
  const auto& f = FieldOf(key);
  auto* spin = new QSpinBox;
  spin->setRange(std::isfinite(f.min) ? int(std::max(f.min, -1e9)) : 0,
                 std::isfinite(f.max) ? int(std::min(f.max, 1e9)) : 1000000);
  const auto p = PointerOf(key);
  AddBinding(
      spin, key,
      [spin, p](const json& j) {
        if (j.contains(p) && j.at(p).is_number()) spin->setValue(j.at(p).get<int>());
      },
      [spin, p](json& j) { j[p] = spin->value(); });
  connect(spin, &QSpinBox::valueChanged, this, [this] { StoreForm(); });
  return spin;
}

QComboBox* RunPanel::BindCombo(const std::string& key,
                               const std::map<std::string, QString>& labels) {
  const auto& f = FieldOf(key);
  auto* combo = new QComboBox;
  combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  for (const std::string& c : f.choices) {
    const auto it = labels.find(c);
    combo->addItem(it == labels.end() ? Q(c) : it->second, Q(c));
  }
  const auto p = PointerOf(key);
  AddBinding(
      combo, key,
      [combo, p](const json& j) {
        if (!j.contains(p) || !j.at(p).is_string()) return;
        const int i = combo->findData(Q(j.at(p).get<std::string>()));
        if (i >= 0) combo->setCurrentIndex(i);
      },
      [combo, p](json& j) { j[p] = combo->currentData().toString().toStdString(); });
  connect(combo, &QComboBox::currentIndexChanged, this, [this] { StoreForm(); });
  return combo;
}

// A line edit for any kind (the "all settings" group): the value as text, parsed by the
// schema; a text the schema rejects shows its message and keeps the previous value.
QLineEdit* RunPanel::BindText(const std::string& key) {
  const auto& f = FieldOf(key);
  auto* edit = new QLineEdit;
  const auto p = PointerOf(key);
  AddBinding(
      edit, key, [edit, p](const json& j) { edit->setText(j.contains(p) ? TextOf(j.at(p)) : ""); },
      [this, edit, p, &f](json& j) {
        const std::string text = edit->text().trimmed().toStdString();
        try {
          j[p] = text.empty() && f.kind == schema::Kind::kOptionalVector3
                     ? json(nullptr)
                     : json::parse(schema::ParseText(f, text, f.key).dump());
        } catch (const InputError& e) {
          text_problem_ = e.what();
        }
      });
  connect(edit, &QLineEdit::editingFinished, this, [this] { StoreForm(); });
  return edit;
}

RunPanel::RunPanel(Document* doc, QWidget* parent)
    : QWidget(parent), doc_(doc), jobs_(new JobRunner(this)) {
  BuildForm();
  poll_ = new QTimer(this);
  poll_->setInterval(100);
  connect(poll_, &QTimer::timeout, this, &RunPanel::PollProgress);
  connect(doc_, &Document::changed, this, &RunPanel::OnProjectChanged);
  connect(doc_, &Document::fileChanged, this, &RunPanel::OnProjectChanged);
  OnProjectChanged();
}

// The job runner (a child) cancels a running run and waits for none: the run's work owns its
// inputs, and the workspace lock it holds goes with it (job_runner.h).
RunPanel::~RunPanel() = default;

QWidget* RunPanel::BuildWhatGroup(QWidget* parent) {
  auto* what = new QGroupBox(tr("What to run"), parent);
  auto* wf = new QFormLayout(what);
  stage_matching_ =
      BindCheck(new QCheckBox(tr("Features, view selection and matching")), "run.run_matching");
  stage_matching_->setToolTip(
      tr("Off: triangulate and adjust the matches already stored in the workspace."));
  stage_adjustment_ = new QCheckBox(tr("Triangulation and adjustment"));
  stage_adjustment_->setChecked(true);
  stage_adjustment_->setToolTip(tr("Off: only match (nothing is stored as a run)."));
  wf->addRow(stage_matching_);
  wf->addRow(stage_adjustment_);
  // "auto" (the default of RunOptions) follows the project: the DEM when it has one.
  scene_ = BindCombo("run.scene", {{"auto", tr("Project's scene (DEM when there is one)")},
                                   {"plane", tr("Ground plane")},
                                   {"dem", tr("DEM")}});
  wf->addRow(tr("Scene"), scene_);
  // "auto" (the default): the guided matcher for the scene (pipeline::ResolveMatcher).
  matcher_ = BindCombo("run.matcher", {{"auto", tr("Guided for the scene (DEM or reconstructing)")},
                                       {"flann-kdtree", tr("FLANN k-d tree (baseline)")},
                                       {"flann-kmeans", tr("FLANN k-means")},
                                       {"flann-auto", tr("FLANN auto-tuned")},
                                       {"homography", tr("Guided: homography")},
                                       {"dem", tr("Guided: DEM")},
                                       {"reconstructing", tr("Reconstructing")},
                                       {"flann", tr("FLANN (= k-d tree)")}});
  matcher_->setMinimumContentsLength(12);
  wf->addRow(tr("Matcher"), matcher_);
  return what;
}

QWidget* RunPanel::BuildTermsGroup(QWidget* parent) {
  auto* terms = new QGroupBox(tr("Cost terms"), parent);
  auto* tg = new QGridLayout(terms);
  tg->addWidget(new QLabel(tr("Term")), 0, 0);
  tg->addWidget(new QLabel(tr("Sigma")), 0, 1);
  tg->addWidget(new QLabel(tr("Robust loss")), 0, 2);
  tg->addWidget(new QLabel(tr("Scale")), 0, 3);
  const std::map<std::string, QString> losses = {{"squared", tr("squared")},
                                                 {"huber", tr("Huber")},
                                                 {"pseudo-huber", tr("pseudo-Huber")},
                                                 {"cauchy", tr("Cauchy")},
                                                 {"blake-zisserman", tr("Blake-Zisserman")},
                                                 {"corrupted-gaussian", tr("corrupted Gaussian")}};
  // Per term: its key, its name, and the sigma that weights it (where it is one number).
  struct Term {
    const char* key;
    QString name;
    const char* sigma;
    int decimals;
    QString unit, special, note;
  };
  const Term rows[] = {
      {"reprojection", tr("Reprojection"), "triangulation.tie_sigma_px", 2, tr("px"), {}, {}},
      {"gps", tr("GPS"), "block.gps_sigma_m", 3, tr("m"), tr("per image"), {}},
      {"ins", tr("INS attitude"), "block.attitude_sigma_deg", 4, tr("°"), tr("per image"), {}},
      {"mounting_priors", tr("Mounting priors"), nullptr, 0, {}, {}, tr("see free parameters")},
      {"camera_groups", tr("Camera groups"), "adjustment.group_sigma_m", 4, tr("m"), {}, {}},
      {"scene", tr("Scene"), "adjustment.scene_sigma_m", 2, tr("m"), {}, {}},
      {"gcp", tr("GCP"), nullptr, 0, {}, {}, tr("point sigmas")}};
  int row = 1;
  for (const Term& t : rows) {
    const std::string base = std::string("adjustment.terms.") + t.key;
    tg->addWidget(BindCheck(new QCheckBox(t.name), base + ".enabled"), row, 0);
    if (t.sigma) {
      tg->addWidget(BindDouble(t.sigma, t.decimals, t.unit, t.special), row, 1);
    } else {
      auto* l = new QLabel(t.note);
      l->setStyleSheet(QStringLiteral("color: gray"));
      tg->addWidget(l, row, 1);
    }
    auto* loss = BindCombo(base + ".loss.type", losses);
    loss->setMinimumContentsLength(7);
    tg->addWidget(loss, row, 2);
    auto* scale = BindDouble(base + ".loss.scale", 2);
    scale->setToolTip(tr("Loss scale in sigmas of the whitened residual"));
    tg->addWidget(scale, row++, 3);
  }
  return terms;
}

QWidget* RunPanel::BuildFreeGroup(QWidget* parent) {
  auto* free = new QGroupBox(tr("Free parameters"), parent);
  auto* fg = new QGridLayout(free);
  int row = 0;
  auto* bias = BindCombo("adjustment.gps_bias", {{"none", tr("fixed")},
                                                 {"block", tr("one per block")},
                                                 {"per-flight", tr("one per flight")}});
  bias->setMinimumContentsLength(8);
  fg->addWidget(new QLabel(tr("GPS bias")), row, 0);
  fg->addWidget(bias, row, 1);
  fg->addWidget(BindDouble("adjustment.gps_bias_sigma_m", 3, tr("m")), row++, 2);
  fg->addWidget(
      BindCheck(new QCheckBox(tr("Bias per image group (flight)")), "block.gps_bias_per_group"),
      row++, 0, 1, 3);
  // The drift exists per image group only (InitialiseBlock): both switches, or none.
  auto* drift = BindCheck(new QCheckBox(tr("GPS drift")), "adjustment.estimate_gps_drift");
  fg->addWidget(drift, row, 0);
  auto* per_group =
      BindCheck(new QCheckBox(tr("per image group (strip)")), "block.drift_per_group");
  drift->setToolTip(tr("The drift is estimated per image group: switching it on ticks that too"));
  connect(drift, &QCheckBox::toggled, per_group, [per_group](bool on) {
    if (on) per_group->setChecked(true);
  });
  fg->addWidget(per_group, row, 1);
  fg->addWidget(BindDouble("adjustment.gps_drift_sigma_m_s", 5, tr("m/s")), row++, 2);
  fg->addWidget(BindCheck(new QCheckBox(tr("Lever arm")), "adjustment.estimate_lever_arm"), row, 0,
                1, 2);
  fg->addWidget(BindDouble("adjustment.lever_arm_sigma_m", 4, tr("m")), row++, 2);
  fg->addWidget(BindCheck(new QCheckBox(tr("Boresight")), "adjustment.estimate_boresight"), row, 0,
                1, 2);
  fg->addWidget(BindDouble("adjustment.boresight_sigma_deg", 4, tr("°")), row++, 2);
  // The scene term's DEM offsets: one per cell, 0 = none (a DEM known exactly).
  fg->addWidget(new QLabel(tr("DEM offset per cell")), row, 0);
  auto* cell = BindDouble("adjustment.scene_cell_m", 0, tr("m"), tr("none"));
  cell->setToolTip(
      tr("Scene term: estimate one vertical DEM offset per cell of this size "
         "(SRTM errors are correlated over hundreds of metres)"));
  fg->addWidget(cell, row, 1);
  fg->addWidget(BindDouble("adjustment.scene_cell_sigma_m", 2, tr("m")), row++, 2);
  fg->addWidget(BindCheck(new QCheckBox(tr("Focal length")), "block.estimate_focal"), row, 0);
  fg->addWidget(BindCheck(new QCheckBox(tr("Principal point")), "block.estimate_principal_point"),
                row, 1);
  fg->addWidget(BindCheck(new QCheckBox(tr("Distortion")), "block.estimate_distortion"), row++, 2);
  fg->addWidget(BindCheck(new QCheckBox(tr("Add GPS bias and boresight when >= 3 GCPs carry them")),
                          "run.auto_systematics"),
                row++, 0, 1, 3);
  return free;
}

QWidget* RunPanel::BuildOutlierGroup(QWidget* parent) {
  auto* outl = new QGroupBox(tr("Outlier removal"), parent);
  auto* of = new QFormLayout(outl);
  of->addRow(tr("Rounds"), BindInt("adjustment.outliers.rounds"));
  of->addRow(tr("Max reprojection error"),
             BindDouble("adjustment.outliers.max_reprojection_px", 2, tr("px")));
  of->addRow(tr("Max scene distance"),
             BindDouble("adjustment.outliers.max_scene_distance_m", 2, tr("m"), tr("off")));
  of->addRow(tr("Min observations per point"), BindInt("adjustment.outliers.min_observations"));
  return outl;
}

// Every key the groups above do not show, generated from the schema (named by its key, as in
// docs/settings.md), behind a switch.
QWidget* RunPanel::BuildAllSettingsGroup(QWidget* parent) {
  auto* box = new QGroupBox(tr("All other settings (keys of docs/settings.md)"), parent);
  box->setCheckable(true);
  box->setChecked(false);
  auto* inner = new QWidget(box);
  auto* form = new QFormLayout(inner);
  auto* outer = new QVBoxLayout(box);
  outer->addWidget(inner);
  inner->setVisible(false);
  connect(box, &QGroupBox::toggled, inner, &QWidget::setVisible);
  std::set<std::string> shown;
  for (const Binding& b : bindings_) shown.insert(b.key);
  for (const auto& f : pipeline::RunSchema().fields) {
    if (shown.count(f.key)) continue;
    QWidget* w = nullptr;
    if (f.kind == schema::Kind::kBool)
      w = BindCheck(new QCheckBox, f.key);
    else if (f.kind == schema::Kind::kChoice)
      w = BindCombo(f.key, {});
    else
      w = BindText(f.key);
    form->addRow(Q(f.key), w);
  }
  return box;
}

void RunPanel::BuildForm() {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  // The form wraps to the dock's width (no sideways scrolling).
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* body = new QWidget(scroll);
  auto* v = new QVBoxLayout(body);
  scroll->setWidget(body);
  outer->addWidget(scroll);

  v->addWidget(BuildWhatGroup(body));
  v->addWidget(BuildTermsGroup(body));
  v->addWidget(BuildFreeGroup(body));
  v->addWidget(BuildOutlierGroup(body));
  v->addWidget(BuildAllSettingsGroup(body));

  error_label_ = new QLabel(body);
  error_label_->setWordWrap(true);
  error_label_->setStyleSheet(QStringLiteral("color: #b00"));
  error_label_->hide();
  v->addWidget(error_label_);
  BuildRunControls(body, v);
  // The dock never gets narrower than the form (which has no sideways scrolling).
  setMinimumWidth(body->minimumSizeHint().width() +
                  scroll->verticalScrollBar()->sizeHint().width() + 2 * scroll->frameWidth() + 2);
  UpdateButtons();
}

void RunPanel::BuildRunControls(QWidget* body, QVBoxLayout* v) {
  // ---- run / cancel + per-stage progress
  auto* buttons = new QHBoxLayout;
  run_button_ = new QPushButton(tr("&Run"), body);
  cancel_button_ = new QPushButton(tr("Cancel"), body);
  buttons->addWidget(run_button_);
  buttons->addWidget(cancel_button_);
  v->addLayout(buttons);
  connect(run_button_, &QPushButton::clicked, this, [this] { StartRun(); });
  connect(cancel_button_, &QPushButton::clicked, this, &RunPanel::CancelRun);
  auto* pg = new QGridLayout;
  int r = 0;
  for (const pipeline::StageInfo& s : pipeline::StageTable()) {
    RunStage st;
    st.id = s.id;
    st.name = StageTitle(s.id);
    st.bar = new QProgressBar(body);
    st.bar->setRange(0, 1000);
    st.bar->setValue(0);
    st.bar->setFormat(QStringLiteral("%p%"));
    st.eta = new QLabel(body);
    st.eta->setMinimumWidth(60);
    pg->addWidget(new QLabel(st.name, body), r, 0);
    pg->addWidget(st.bar, r, 1);
    pg->addWidget(st.eta, r++, 2);
    stages_.push_back(st);
  }
  v->addLayout(pg);
  message_ = new QLabel(body);
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: gray"));
  v->addWidget(message_);

  // ---- stored runs
  auto* runs_box = new QGroupBox(tr("Runs"), body);
  auto* rv = new QVBoxLayout(runs_box);
  runs_ = new QTreeWidget(runs_box);
  runs_->setHeaderLabels(
      {tr("Run"), tr("Created"), tr("Matcher"), tr("Scene"), tr("Reproj. RMS"), tr("CP RMSE H/V")});
  runs_->setRootIsDecorated(false);
  runs_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  runs_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  runs_->setMinimumHeight(140);
  rv->addWidget(runs_);
  auto* rb = new QHBoxLayout;
  auto* show = new QPushButton(tr("Review"), runs_box);
  auto* compare = new QPushButton(tr("Compare two"), runs_box);
  auto* reuse = new QPushButton(tr("Use its settings"), runs_box);
  rb->addWidget(show);
  rb->addWidget(compare);
  rb->addWidget(reuse);
  rv->addLayout(rb);
  v->addWidget(runs_box);
  v->addStretch(1);
  auto selected_ids = [this] {
    std::vector<int64_t> ids;
    for (QTreeWidgetItem* it : runs_->selectedItems())
      ids.push_back(it->data(0, Qt::UserRole).toLongLong());
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  connect(show, &QPushButton::clicked, this, [this, selected_ids] {
    const auto ids = selected_ids();
    if (!ids.empty()) emit showRun(ids.back());
  });
  connect(runs_, &QTreeWidget::itemDoubleClicked, this,
          [this](QTreeWidgetItem* it) { emit showRun(it->data(0, Qt::UserRole).toLongLong()); });
  connect(compare, &QPushButton::clicked, this, [this, selected_ids] {
    const auto ids = selected_ids();
    if (ids.size() == 2)
      emit compareRuns(ids[0], ids[1]);
    else
      emit status(tr("Select exactly two runs to compare."));
  });
  connect(reuse, &QPushButton::clicked, this, [this, selected_ids] {
    const auto ids = selected_ids();
    if (ids.empty()) return;
    try {
      const Workspace ws(Workspace::PathForProject(doc_->project().file),
                         Workspace::Mode::kReadOnly);
      SetSettings(pipeline::LoadRunSettings(ws, ids.back()));  // the settings alone: cheap
    } catch (const std::exception& e) {
      LogError(e.what());
    }
  });
}

void RunPanel::LoadForm() {
  loading_form_ = true;
  for (const Binding& b : bindings_) b.load(settings_);
  loading_form_ = false;
}

void RunPanel::StoreForm() {
  if (loading_form_) return;
  const json::json_pointer truth("/run/correspondences_from_truth");
  const bool from_truth = settings_.contains(truth) && settings_.at(truth).is_boolean() &&
                          settings_.at(truth).get<bool>();
  text_problem_.clear();
  for (const Binding& b : bindings_) b.store(settings_);
  // Validate now, so a bad combination shows before Run.
  try {
    if (!text_problem_.empty()) throw InputError(text_problem_);
    pipeline::RunOptions o = pipeline::RunOptionsFromJson(settings_);
    if (!from_truth && o.correspondences_from_truth) {  // switched on: the CLI's tie sigma
      pipeline::UseTruthCorrespondences(&o);
      settings_ = pipeline::RunOptionsToJson(o);
      LoadForm();
    }
    error_label_->hide();
  } catch (const std::exception& e) {
    error_label_->setText(Q(e.what()));
    error_label_->show();
  }
  UpdateButtons();
}

void RunPanel::SetSettings(const nlohmann::ordered_json& settings) {
  // A stored run also holds the project's features/selection/matching sections: skip them.
  settings_ = pipeline::RunOptionsToJson(pipeline::RunOptionsFromJson(settings, {}, {}, {}, true));
  LoadForm();
  StoreForm();
}

void RunPanel::OnProjectChanged() {
  // Re-initialise from the project's defaults only when another project was opened; edits of
  // the same project keep the operator's form.
  const std::string file = doc_->project().file.string();
  if (file == settings_for_ && !settings_.empty()) return;
  settings_for_ = file;
  try {
    settings_ = pipeline::RunOptionsToJson(pipeline::RunOptionsFromProject(doc_->project()));
  } catch (const std::exception& e) {
    LogWarning(std::string("run settings of the project: ") + e.what() + " (using defaults)");
    // The project's defaults (an EXIF camera self-calibrates), as the CLI's base.
    settings_ = pipeline::RunOptionsToJson(pipeline::ProjectDefaults(doc_->project()));
  }
  LoadForm();
  StoreForm();
  RefreshRuns();
}

bool RunPanel::IsRunning() const {
  return jobs_->IsRunning("run");
}

void RunPanel::UpdateButtons() {
  const bool running = IsRunning();
  run_button_->setEnabled(!running && error_label_->isHidden());
  cancel_button_->setEnabled(running);
}

namespace {
// The run's work, on a worker thread: exactly the CLI's pipeline (RunPipeline) over the stages
// up to `last`, then the run stored as `run` stores it. Owns its inputs (job_runner.h).
RunOutcome RunJob(const Project& project, const pipeline::RunOptions& options, pipeline::Stage last,
                  Progress& progress) {
  RunOutcome o;
  try {
    const std::filesystem::path db = Workspace::PathForProject(project.file);
    const WorkspaceLock lock(db);  // one writer per workspace ("in use by PID n")
    Workspace ws(db);
    const pipeline::RunResult result = pipeline::RunPipeline(project, ws, options, progress, last);
    const pipeline::RunReport& r = result.report;
    if (last != pipeline::Stage::kReport) {
      o.summary = r.matching_method.empty() ? "matching: " : r.matching_method + ": ";
      o.summary += std::to_string(r.pairs.value_or(0)) + " pairs, " +
                   std::to_string(r.correspondences_verified) + " verified correspondences";
    } else {
      if (const auto failed = pipeline::FailedRunReason(r)) throw InputError(*failed);
      o.run_id = pipeline::SaveRun(ws, project, options, result);
      const auto& a = r.adjustment;
      o.summary = "run " + std::to_string(o.run_id) + ": " + std::to_string(a.points) +
                  " points, reprojection RMS " + std::to_string(a.reprojection.rms) + " px";
    }
    o.ok = true;
  } catch (const pipeline::RunCancelled& e) {
    o.cancelled = true;
    o.kept = e.kept();
  } catch (const Cancelled&) {
    o.cancelled = true;
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  return o;
}
}  // namespace

bool RunPanel::StartRun() {
  if (IsRunning()) return false;
  const Project project = doc_->project();
  if (doc_->filePath().isEmpty() || project.file.empty()) {
    const QString msg = tr("Save the project first: runs are stored in its workspace.");
    message_->setText(msg);
    emit status(msg);
    return false;
  }
  if (project.images.empty()) {
    message_->setText(tr("The project has no images."));
    return false;
  }
  pipeline::RunOptions options;
  try {
    options = pipeline::RunOptionsFromJson(settings_);
  } catch (const std::exception& e) {
    message_->setText(Q(e.what()));
    return false;
  }
  // The gate of `run` and `check` (core/pipeline/checks.h): errors stop the run before it starts.
  if (const QString blocked = BlockingProblems(project, options); !blocked.isEmpty()) {
    message_->setText(blocked);
    emit status(blocked);
    return false;
  }
  // Without triangulation and adjustment the run ends after matching (nothing is stored).
  const pipeline::Stage last =
      stage_adjustment_->isChecked() ? pipeline::Stage::kReport : pipeline::Stage::kMatching;
  const pipeline::StagePlan plan = pipeline::PlanStages(options, last);
  for (RunStage& s : stages_) {
    std::tie(s.begin, s.end) = plan.Range(s.id);
    s.bar->setValue(0);
    s.eta->clear();
    s.started_set = false;
    s.bar->setEnabled(plan.Has(s.id));
    if (plan.Has(s.id)) continue;
    // Not run: the matching part when the matches are stored, the rest when matching only.
    s.eta->setText(s.id < pipeline::Stage::kTriangulation ? tr("stored") : tr("off"));
  }
  jobs_->Start(
      "run",
      [project, options, last](Progress& progress) {
        return RunJob(project, options, last, progress);
      },
      [this](RunOutcome o) { OnFinished(std::move(o)); });
  message_->setText(tr("Running..."));
  poll_->start();
  UpdateButtons();
  return true;
}

void RunPanel::CancelRun() {
  if (!IsRunning()) return;
  // Interrupt, not Cancel: the run's outcome (what the completed stages kept) still arrives.
  jobs_->Interrupt("run");
  message_->setText(tr("Cancelling..."));
  cancel_button_->setEnabled(false);
}

QString RunPanel::StageNote(pipeline::Stage stage) const {
  for (const RunStage& s : stages_)
    if (s.id == stage) return s.eta->text();
  return {};
}

double RunPanel::CurrentFraction() const {
  const auto st = jobs_->Status("run");
  return st ? st->fraction : 0.0;
}

QString RunPanel::CurrentStage() const {
  const auto st = jobs_->Status("run");
  if (!st || st->stage < 0) return QString();
  return StageTitle(pipeline::Stage(st->stage));
}

void RunPanel::PollProgress() {
  const auto st = jobs_->Status("run");
  if (!st) return;
  const double f = st->fraction;
  const auto now = std::chrono::steady_clock::now();
  for (RunStage& s : stages_) {
    if (!s.bar->isEnabled() || s.end <= s.begin) continue;
    // The reporting stage's own fraction; the stages before it in the plan are done.
    const double local = st->stage == int(s.id)
                             ? st->stage_fraction
                             : std::clamp((f - s.begin) / (s.end - s.begin), 0.0, 1.0);
    if ((f > s.begin || st->stage == int(s.id)) && !s.started_set) {
      s.started = now;
      s.started_set = true;
    }
    s.bar->setValue(int(std::lround(local * 1000)));
    if (local >= 1.0) {
      s.eta->setText(tr("done"));
    } else if (s.started_set && local > 0.01) {
      const double elapsed = std::chrono::duration<double>(now - s.started).count();
      s.eta->setText(tr("ETA %1").arg(FormatEta(elapsed / local * (1 - local))));
    }
  }
  if (!st->message.empty()) message_->setText(Q(st->message));
}

void RunPanel::OnFinished(RunOutcome outcome) {
  poll_->stop();
  last_ = std::move(outcome);
  if (last_.ok) {
    for (RunStage& s : stages_)
      if (s.bar->isEnabled()) {
        s.bar->setValue(1000);
        s.eta->setText(tr("done"));
      }
    message_->setText(Q(last_.summary));
    LogInfo(last_.summary);
  } else if (last_.cancelled) {
    message_->setText(
        tr("Cancelled; %1.")
            .arg(last_.kept.empty() ? tr("the workspace is unchanged") : Q(last_.kept)));
    for (RunStage& s : stages_)
      if (s.bar->isEnabled() && s.bar->value() < 1000) s.eta->setText(tr("cancelled"));
    LogWarning("run cancelled" + (last_.kept.empty() ? std::string() : "; " + last_.kept));
  } else {
    message_->setText(tr("Run failed: %1").arg(Q(last_.error)));
    LogError("run failed: " + last_.error);
  }
  UpdateButtons();
  RefreshRuns();
  emit status(message_->text());
  emit runFinished(last_.ok, last_.run_id);
}

void RunPanel::RefreshRuns() {
  runs_->clear();
  const Project& project = doc_->project();
  if (project.file.empty()) return;
  const std::filesystem::path db = Workspace::PathForProject(project.file);
  if (!std::filesystem::exists(db)) return;
  try {
    const Workspace ws(db, Workspace::Mode::kReadOnly);
    for (const pipeline::RunInfo& r : pipeline::ListRuns(ws)) {
      auto* it = new QTreeWidgetItem(runs_);
      it->setData(0, Qt::UserRole, qint64(r.id));
      it->setText(0, r.label.empty() ? QString::number(r.id)
                                     : QStringLiteral("%1 %2").arg(r.id).arg(Q(r.label)));
      it->setText(1, Q(r.created));
      it->setText(2, Q(r.matcher));
      it->setText(3, Q(r.scene));
      it->setText(4, QStringLiteral("%1 px").arg(r.reprojection_rms_px, 0, 'f', 3));
      if (r.check_points > 0)
        it->setText(5, QStringLiteral("%1 / %2 m")
                           .arg(r.cp_rmse_horizontal_m, 0, 'f', 3)
                           .arg(r.cp_rmse_vertical_m, 0, 'f', 3));
      it->setToolTip(0, tr("%1 images, %2 points, %3 observations, %4 outliers removed")
                            .arg(r.images)
                            .arg(r.points)
                            .arg(r.observations)
                            .arg(r.outliers_removed));
    }
  } catch (const std::exception& e) {
    LogWarning(std::string("runs: ") + e.what());
  }
}

std::vector<int64_t> RunPanel::RunIds() const {
  std::vector<int64_t> ids;
  for (int i = 0; i < runs_->topLevelItemCount(); ++i)
    ids.push_back(runs_->topLevelItem(i)->data(0, Qt::UserRole).toLongLong());
  return ids;
}

}  // namespace aerotri::gui
