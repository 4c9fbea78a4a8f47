// The run panel's form is the option schema's (issue 16 item 1): every settings key of
// pipeline::RunSchema() has exactly one control (objectName = the key), changing the control
// changes exactly that key of the settings JSON (and the core reads it back), and the GPS-drift
// and truth-correspondence controls follow the core's policies.

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSpinBox>
#include <QTest>
#include <cmath>

#include "app/gui/document.h"
#include "app/gui/run_panel.h"
#include "core/pipeline/settings.h"
#include "tests/gui/gui_test_main.h"

namespace aerotri {
namespace {

using json = nlohmann::json;

json::json_pointer PointerOf(const std::string& key) {
  std::string p = "/" + key;
  for (char& c : p)
    if (c == '.') c = '/';
  return json::json_pointer(p);
}

json At(const gui::RunPanel& panel, const std::string& key) {
  return json::parse(panel.Settings().dump()).at(PointerOf(key));
}

// Changes the control to another valid value; returns the JSON the key must then hold.
json ChangeControl(QWidget* w, const schema::FieldInfo& f) {
  if (auto* box = qobject_cast<QCheckBox*>(w)) {
    box->setChecked(!box->isChecked());
    return box->isChecked();
  }
  if (auto* combo = qobject_cast<QComboBox*>(w)) {
    combo->setCurrentIndex((combo->currentIndex() + 1) % combo->count());
    return combo->currentData().toString().toStdString();
  }
  if (auto* spin = qobject_cast<QSpinBox*>(w)) {
    spin->setValue(spin->value() < spin->maximum() ? spin->value() + 1 : spin->value() - 1);
    return spin->value();
  }
  if (auto* spin = qobject_cast<QDoubleSpinBox*>(w)) {
    const double step = std::pow(10.0, -spin->decimals());
    double v = std::round((spin->value() * 1.5 + 0.25) / step) * step;
    if (v > spin->maximum()) v = spin->minimum() + 0.5 * (spin->maximum() - spin->minimum());
    spin->setValue(v);
    const double got = spin->value();
    if (f.kind == schema::Kind::kVector3 || f.kind == schema::Kind::kOptionalVector3)
      return json::array({got, got, got});
    return got;
  }
  if (auto* edit = qobject_cast<QLineEdit*>(w)) {
    QString text;
    if (f.kind == schema::Kind::kNumber) {
      const double x = edit->text().toDouble();
      const double v = x * 1.5 + 0.25 <= f.max ? x * 1.5 + 0.25 : x * 0.5;
      text = QString::number(v, 'g', 17);
    } else if (f.kind == schema::Kind::kInteger) {
      const long long x = edit->text().toLongLong();
      text = QString::number(double(x + 1) <= f.max ? x + 1 : x - 1);
    } else if (f.kind == schema::Kind::kString) {
      text = QStringLiteral("k1,k2");
    } else {
      text = QStringLiteral("0.25, 0.5, 0.75");
    }
    edit->setText(text);
    emit edit->editingFinished();
    return schema::ParseText(f, text.toStdString(), f.key);
  }
  return nullptr;
}

bool Same(const json& a, const json& b) {
  if (a.is_number() && b.is_number())
    return std::abs(a.get<double>() - b.get<double>()) <= 1e-9 * (1 + std::abs(b.get<double>()));
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (size_t i = 0; i < a.size(); ++i)
      if (!Same(a[i], b[i])) return false;
    return true;
  }
  return a == b;
}

}  // namespace

class RunFormTest : public QObject {
  Q_OBJECT

 private slots:
  void everyKeyHasExactlyOneControl() {
    gui::Document doc;
    gui::RunPanel panel(&doc);
    for (const auto& f : pipeline::RunSchema().fields) {
      const auto found = panel.findChildren<QWidget*>(QString::fromStdString(f.key));
      QVERIFY2(found.size() == 1, f.key.c_str());
    }
  }

  void everyKeyRoundTripsThroughTheForm() {
    gui::Document doc;
    gui::RunPanel panel(&doc);
    int changed = 0;
    for (const auto& f : pipeline::RunSchema().fields) {
      auto* w = panel.findChild<QWidget*>(QString::fromStdString(f.key));
      QVERIFY2(w, f.key.c_str());
      const json before = At(panel, f.key);
      const json expected = ChangeControl(w, f);
      QVERIFY2(!expected.is_null() || f.kind == schema::Kind::kOptionalVector3, f.key.c_str());
      const json after = At(panel, f.key);
      QVERIFY2(Same(after, expected),
               (f.key + ": " + after.dump() + " != " + expected.dump()).c_str());
      QVERIFY2(!Same(after, before), (f.key + " did not change").c_str());
      // The core reads what the form wrote (the field's own value, through the schema).
      const pipeline::RunOptions o =
          pipeline::RunOptionsFromJson(json::parse(panel.Settings().dump()), {}, {}, {}, false);
      QVERIFY2(Same(f.get(o), after), f.key.c_str());
      ++changed;
    }
    QCOMPARE(changed, int(pipeline::RunSchema().fields.size()));
    // And back: settings put into the form come out unchanged (every value).
    const json settings = json::parse(panel.Settings().dump());
    panel.SetSettings(panel.Settings());
    QVERIFY(json::parse(panel.Settings().dump()) == settings);
  }

  void gpsDriftSwitchesTheDriftPerGroupOn() {
    gui::Document doc;
    gui::RunPanel panel(&doc);
    QVERIFY(At(panel, "block.drift_per_group") == json(false));
    auto* drift = panel.findChild<QCheckBox*>(QStringLiteral("adjustment.estimate_gps_drift"));
    QVERIFY(drift);
    drift->setChecked(true);
    // Both: InitialiseBlock makes drift parameters only per group.
    QVERIFY(At(panel, "adjustment.estimate_gps_drift") == json(true));
    QVERIFY(At(panel, "block.drift_per_group") == json(true));
    const auto o = pipeline::RunOptionsFromJson(json::parse(panel.Settings().dump()));
    QVERIFY(o.adjustment.adjust.estimate_gps_drift && o.block.drift_per_group);
  }

  void truthCorrespondencesSetTheTieSigmaAsTheCli() {
    gui::Document doc;
    gui::RunPanel panel(&doc);
    auto* noise = panel.findChild<QLineEdit*>(QStringLiteral("run.truth_correspondences.noise_px"));
    QVERIFY(noise);
    noise->setText(QStringLiteral("0.02"));
    emit noise->editingFinished();
    panel.findChild<QCheckBox*>(QStringLiteral("run.correspondences_from_truth"))->setChecked(true);
    // pipeline::TieSigmaForTruthNoise: the noise, at least 0.05 px.
    QVERIFY(At(panel, "triangulation.tie_sigma_px").get<double>() == 0.05);
    auto* tie = panel.findChild<QDoubleSpinBox*>(QStringLiteral("triangulation.tie_sigma_px"));
    QCOMPARE(tie->value(), 0.05);
  }
};

}  // namespace aerotri

int main(int argc, char** argv) {
  return aerotri::test::RunGuiTest<aerotri::RunFormTest>(argc, argv, "test_gui_run_form");
}

#include "test_gui_run_form.moc"
