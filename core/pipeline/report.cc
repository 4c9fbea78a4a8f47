#include "core/pipeline/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/camera/attitude.h"
#include "core/project/json_codec.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace aerotri::pipeline {
namespace {

using ojson = nlohmann::ordered_json;

template <typename T>
ojson Opt(const std::optional<T>& v) {
  return v ? ojson(*v) : ojson(nullptr);
}

ojson Finite(double v) {
  return std::isfinite(v) ? ojson(v) : ojson(nullptr);
}

// A statistic of `count` points; null without points, not 0: a script (or an operator) must not
// read an empty check-point set as a perfect one.
ojson OfPoints(size_t count, double v) {
  return count > 0 ? ojson(v) : ojson(nullptr);
}

ojson Component(const Stats& s, size_t count) {
  return {{"mean", OfPoints(count, s.mean)},
          {"median", OfPoints(count, s.median)},
          {"std", OfPoints(count, s.std)},
          {"max", OfPoints(count, s.max_abs)},
          {"mean_standard_error", Finite(s.mean_standard_error)}};  // null below 2 points
}

ojson Control(const ControlEvaluation& e) {
  ojson points = ojson::array();
  for (const PointError& p : e.points)
    points.push_back(
        {{"id", p.id},
         {"observations", p.observations},
         {"error_m", json_codec::ToJson(p.error)},
         {"predicted_sigma_m", p.sigma ? json_codec::ToJson(*p.sigma) : ojson(nullptr)}});
  return {{"count", e.count},
          {"x", Component(e.x, e.count)},
          {"y", Component(e.y, e.count)},
          {"z", Component(e.z, e.count)},
          {"norm",
           {{"mean", OfPoints(e.count, e.norm.mean)},
            {"median", OfPoints(e.count, e.norm.median)},
            {"max", OfPoints(e.count, e.norm.max)},
            {"rms", OfPoints(e.count, e.norm.rms)}}},
          {"predicted_sigma_m",
           e.predicted_sigma ? json_codec::ToJson(*e.predicted_sigma) : ojson(nullptr)},
          {"mean_predicted_sigma_m",
           e.mean_predicted_sigma ? json_codec::ToJson(*e.mean_predicted_sigma) : ojson(nullptr)},
          {"points", points}};
}

const char* AxisName(int axis) {
  static const char* names[] = {"X (east)", "Y (north)", "Z (up)"};
  return names[std::clamp(axis, 0, 2)];
}

// Atomic (temp, fsync, rename): an interrupted run never leaves a truncated report.
void WriteFile(const std::filesystem::path& path, const std::string& text) {
  WriteFileAtomically(path, text);
}

}  // namespace

std::string MeanBiasWarning(const std::string& what, const MeanBias& b) {
  char shared[160] = "";
  if (std::isfinite(b.predicted_sigma))
    std::snprintf(shared, sizeof shared,
                  "; predicted sigma of the mean %.4f m, with the error the points share through "
                  "their cameras",
                  b.predicted_sigma);
  char text[520];
  std::snprintf(text, sizeof text,
                "%s: the mean %s error %+.4f m lies %.1f standard errors from zero (standard "
                "error %.4f m over %zu points%s): a systematic offset rather than noise.",
                what.c_str(), AxisName(b.axis), b.mean, b.Ratio(), b.standard_error, b.count,
                shared);
  return text;
}

std::vector<std::string> ReportWarnings(const RunReport& report) {
  std::vector<std::string> out;
  const AdjustmentSummary& a = report.adjustment;
  for (const auto& [what, e] :
       {std::pair<const char*, const ControlEvaluation*>{"Check points", &a.check_points},
        {"GCPs (re-intersected)", &a.gcps}})
    for (const MeanBias& b : SignificantMeanBiases(e->x, e->y, e->z, e->mean_predicted_sigma))
      out.push_back(MeanBiasWarning(what, b));
  return out;
}

nlohmann::ordered_json ReportToJson(const RunReport& r) {
  const AdjustmentSummary& a = r.adjustment;
  ojson j;
  j["images"] = r.images;
  j["timings_s"] = {
      {"features", Opt(r.timings.features)}, {"view_selection", Opt(r.timings.view_selection)},
      {"matching", Opt(r.timings.matching)}, {"triangulation", r.timings.triangulation},
      {"adjustment", r.timings.adjustment},  {"total", r.timings.total}};
  j["view_selection"] = {{"scene", r.scene},
                         {"pairs", Opt(r.pairs)},
                         {"min_overlap", Opt(r.min_overlap)},
                         {"max_angle_deg", Opt(r.max_angle_deg)},
                         {"pairs_added_for_connectivity", Opt(r.pairs_added_for_connectivity)}};
  j["matching"] = {{"method", r.matching_method},
                   {"correspondences_all", r.correspondences_all},
                   {"correspondences_verified", r.correspondences_verified},
                   {"prediction_error_px",
                    {{"before_median", Opt(r.prediction_before_median_px)},
                     {"after_median", Opt(r.prediction_after_median_px)}}},
                   {"mean_observations_per_point", r.triangulation.mean_observations_per_point}};
  ojson bias = ojson::array();
  if (r.gps_bias_m.size() == 1)
    bias = json_codec::ToJson(r.gps_bias_m[0]);
  else
    for (const auto& b : r.gps_bias_m) bias.push_back(json_codec::ToJson(b));
  j["adjustment"] = {{"iterations", a.loop.final.iterations},
                     {"points", a.points},
                     {"observations", a.observations},
                     {"outliers_removed", a.loop.removed_total},
                     {"reprojection_px",
                      {{"x",
                        {{"mean", a.reprojection.x.mean},
                         {"std", a.reprojection.x.std},
                         {"max", a.reprojection.x.max_abs}}},
                       {"y",
                        {{"mean", a.reprojection.y.mean},
                         {"std", a.reprojection.y.std},
                         {"max", a.reprojection.y.max_abs}}},
                       {"rms", a.reprojection.rms}}},
                     {"check_points", Control(a.check_points)},
                     {"gcps", Control(a.gcps)},
                     {"gps_bias_m", bias},
                     {"lever_arm_m", json_codec::ToJson(r.lever_arm_m)},
                     {"boresight_deg", json_codec::ToJson(r.boresight_deg)}};
  if (r.ground_truth)
    j["ground_truth"] = {{"camera_position_rmse_m", r.ground_truth->camera_position_rmse_m},
                         {"camera_rotation_rmse_deg", r.ground_truth->camera_rotation_rmse_deg},
                         {"point_rmse_m", r.ground_truth->point_rmse_m}};
  return j;
}

std::string CamerasCsv(const PipelineState& state) {
  const geo::Georeference& g = *state.georef;
  const bool geographic = g.crs_info().kind == geo::CrsKind::kGeographic;
  std::string out = "name,x,y,z,omega,phi,kappa\n";
  char line[512];
  for (size_t c = 0; c < state.block.cameras.size(); ++c) {
    if (!state.has_pose[c]) continue;
    const adjust::Camera& cam = state.block.cameras[c];
    const Eigen::Vector3d map = g.EnuToMap(cam.C);
    const OmegaPhiKappa opk =
        OpkFromCameraRotation(cam.pose().R_cam_from_world, g.R_enu_from_grid(map));
    std::string name = cam.name;
    if (name.find_first_of(",\"") != std::string::npos) {
      std::string q = "\"";
      for (char ch : name) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      name = q + "\"";
    }
    if (geographic)
      std::snprintf(line, sizeof line, ",%.9f,%.9f,%.4f,%.9f,%.9f,%.9f\n", map.x(), map.y(),
                    map.z(), opk.omega_deg, opk.phi_deg, opk.kappa_deg);
    else
      std::snprintf(line, sizeof line, ",%.4f,%.4f,%.4f,%.9f,%.9f,%.9f\n", map.x(), map.y(),
                    map.z(), opk.omega_deg, opk.phi_deg, opk.kappa_deg);
    out += name + line;
  }
  return out;
}

void WriteReport(const RunReport& report, const PipelineState& state,
                 const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(Location{dir.string(), 0, ""}, "cannot create the output folder");
  WriteFile(dir / "report.json", ReportToJson(report).dump(2) + "\n");
  WriteFile(dir / "report.html", ReportToHtml(report, state.block));
  WriteFile(dir / "cameras.csv", CamerasCsv(state));
}

}  // namespace aerotri::pipeline
