// aerotri-cli measure PROJECT [--points ID,...] [--mode detect|lsm|both]
//         [--target square|circle|cross|checkerboard] [--target-size M] [--dry-run]
// Measures control points in every image where they are predicted (core/pipeline/
// measure_points.h): target detection near the prediction and/or least-squares matching from
// the point's best manual observation, each through the quality gates of core/measure.
//   --points       comma-separated control point ids (default: every point)
//   --mode         detect: targets only; lsm: matching from a manual observation only;
//                  both (default): targets, then matching where no target passed the gates
//                  (from a manual observation, else from the best detected target)
//   --target       the signal painted on the ground (default square: white on black)
//   --target-size  its side or diameter on the ground, metres (checks the blob size; default
//                  0 = unknown)
//   --pixel-samples  N: the images sample each pixel at N x N points (a renderer's
//                  supersampling, `aerotri-cli synth`: 2) rather than integrating over it; used
//                  by the square model (with --target-size); default 0 = area integration
//   --dry-run      print the table, leave the project file unchanged
// Writes the measured observations (sigma_px, source "auto-target" | "auto-lsm") into PROJECT,
// replacing earlier automatic ones; manual observations are never overwritten. Prints per point
// one line per image: image, status (or the rejection's name), x, y, sigma_px, correlation
// (LSM only), detail.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/measure/transfer.h"
#include "core/pipeline/measure_points.h"
#include "core/project/project.h"
#include "core/util/error.h"

namespace aerotri::cli {
namespace {

const char* kUsage =
    "measure PROJECT [--points ID,...] [--mode detect|lsm|both] "
    "[--target square|circle|cross|checkerboard] [--target-size M] [--pixel-samples N] "
    "[--dry-run]";

measure::Mode ParseMode(const std::string& s) {
  for (measure::Mode m : {measure::Mode::kDetect, measure::Mode::kLsm, measure::Mode::kBoth})
    if (s == measure::ToString(m)) return m;
  throw InputError("aerotri-cli measure: --mode must be detect, lsm or both (got '" + s + "')");
}

measure::TargetKind ParseTarget(const std::string& s) {
  for (measure::TargetKind k : {measure::TargetKind::kSquare, measure::TargetKind::kCircle,
                                measure::TargetKind::kCross, measure::TargetKind::kCheckerboard})
    if (s == measure::ToString(k)) return k;
  throw InputError(
      "aerotri-cli measure: --target must be square, circle, cross or checkerboard (got '" + s +
      "')");
}

std::vector<std::string> SplitIds(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string id; std::getline(in, id, ',');) {
    if (id.empty())
      throw InputError("aerotri-cli measure: --points has an empty id in '" + s + "'");
    out.push_back(id);
  }
  return out;
}

void PrintPoint(const pipeline::PointMeasurement& pm) {
  int measured = 0;
  for (const auto& m : pm.results) measured += m.status == measure::Status::kMeasured;
  std::printf("# point %s: %d of %zu predicted images measured (%zu manual kept), %.2f s\n",
              pm.point.c_str(), measured, pm.results.size(), pm.manual.size(), pm.seconds);
  if (pm.results.empty() && pm.manual.empty())
    std::printf("  (predicted outside every image, or no position)\n");
  for (const std::string& im : pm.manual) std::printf("  %-24s %-20s\n", im.c_str(), "manual");
  for (size_t i = 0; i < pm.results.size(); ++i) {
    const measure::ImageMeasurement& m = pm.results[i];
    const bool ok = m.status == measure::Status::kMeasured;
    const std::string status = ok ? m.source : measure::ToString(m.status);
    const Eigen::Vector2d px = ok ? m.px : m.predicted;
    std::printf("  %-24s %-20s %10.3f %10.3f %9.4f %7.4f  %s\n", pm.images[i].c_str(),
                status.c_str(), px.x(), px.y(), m.sigma_px, m.correlation, m.detail.c_str());
  }
}

int RunMeasure(const Argv& argv, Progress& progress) {
  Args args("measure", argv, {"points", "mode", "target", "target-size", "pixel-samples"},
            {"dry-run"});
  args.RequirePositional(1, kUsage);
  Project project = LoadProject(args.positional()[0]);
  measure::MeasureOptions options;
  options.mode = ParseMode(args.GetOr("mode", "both"));
  options.target.kind = ParseTarget(args.GetOr("target", "square"));
  if (const auto size = args.GetDouble("target-size")) {
    if (!(*size >= 0) || !std::isfinite(*size))
      throw InputError("aerotri-cli measure: --target-size must be >= 0 metres");
    options.target_size_m = *size;
  }
  if (const auto n = args.GetInt("pixel-samples")) {
    if (*n < 0 || *n > 16)
      throw InputError("aerotri-cli measure: --pixel-samples must be 0..16 (got " +
                       std::to_string(*n) + ")");
    options.point_samples = int(*n);
  }
  const std::vector<std::string> ids =
      args.Has("points") ? SplitIds(*args.Get("points")) : std::vector<std::string>{};
  const auto results = pipeline::MeasureControlPoints(project, ids, options, progress);
  std::printf("%-26s %-20s %10s %10s %9s %7s  %s\n", "  image", "status", "x", "y", "sigma_px",
              "corr", "detail");
  for (const auto& pm : results) PrintPoint(pm);
  const int written = pipeline::ApplyMeasurements(project, results);
  if (args.Has("dry-run")) {
    std::printf("dry run: %d observations measured, project unchanged\n", written);
    return 0;
  }
  SaveProject(project, project.file);
  std::printf("wrote %d observations to %s\n", written, project.file.string().c_str());
  return 0;
}

const CommandRegistration kRegistration(
    {"measure", kUsage,
     "measure control points in every image (target detection, least-squares matching)",
     &RunMeasure});
}  // namespace

}  // namespace aerotri::cli
