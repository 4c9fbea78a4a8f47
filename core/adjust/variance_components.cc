// The tie-point variance component (bundle_adjuster.h): the tie sigma estimated from the ties'
// own residuals and redundancy, the block re-adjusted with it.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/adjust/bundle_adjuster.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::adjust {
namespace {

bool IsTie(const Block& block, const Observation& ob) {
  const Point& p = block.points[ob.point];
  return ob.active && p.active && p.kind == PointKind::kTie;
}

double MedianTieSigma(const Block& block) {
  std::vector<double> s;
  for (const Observation& ob : block.observations)
    if (IsTie(block, ob)) s.push_back(ob.sigma_px);
  if (s.empty()) return 0;
  std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
  return s[s.size() / 2];
}

}  // namespace

std::vector<std::string> VarianceComponentOptions::Check() const {
  std::vector<std::string> p;
  if (max_iterations < 1 || max_iterations > 100)
    p.push_back("variance_components.max_iterations must be in [1, 100] (got " +
                std::to_string(max_iterations) + ")");
  if (!(tolerance > 0 && tolerance < 1))
    p.push_back("variance_components.tolerance must be in (0, 1)");
  return p;
}

VarianceComponentResult EstimateTieVariance(Block& block, const AdjustOptions& options,
                                            const VarianceComponentOptions& vc,
                                            AdjustSummary* final, Progress& progress) {
  if (auto problems = vc.Check(); !problems.empty())
    throw InputError(Location{"", 0, "adjustment options"}, problems.front());
  VarianceComponentResult out;
  out.stated_tie_sigma_px = out.estimated_tie_sigma_px = MedianTieSigma(block);
  // The outlier loop's last adjustment may have stopped at its removal tolerances
  // (FinalAdjustment::kAfterRemoval): converge it when no re-adjustment does.
  const auto converge = [&] {
    if (final && (final->function_tolerance > options.function_tolerance ||
                  final->step_tolerance_px > options.step_tolerance_px))
      *final = Adjust(block, options, progress);
  };
  if (!vc.tie_points || !final || !options.reprojection.enabled) {
    converge();
    return out;
  }
  const Block backup = block;
  try {
    for (int it = 0; it <= vc.max_iterations; ++it) {
      double omega = 0;
      int n = 0;
      for (const Observation& ob : block.observations) {
        if (!IsTie(block, ob)) continue;
        const auto r = ReprojectionResidual(block, ob);
        if (!r) continue;
        omega += r->squaredNorm() / (ob.sigma_px * ob.sigma_px);
        n += 2;
      }
      const double redundancy = double(n) - double(final->parameters) + 7.0;
      // Too few ties to tell their sigma from the datum's: keep the stated one.
      if (n < 200 || redundancy < 0.1 * n) {
        if (it == 0)
          LogInfo("variance components: " + std::to_string(n / 2) +
                  " tie observations are too few to estimate their sigma; the stated one stays");
        break;
      }
      const double factor = std::sqrt(omega / redundancy);
      out.tie_redundancy = redundancy;
      out.estimated = true;
      if (std::abs(factor - 1) <= vc.tolerance || it == vc.max_iterations) break;
      for (Observation& ob : block.observations)
        if (IsTie(block, ob)) ob.sigma_px *= factor;
      auto sub = progress.Sub(double(it) / vc.max_iterations, double(it + 1) / vc.max_iterations,
                              "tie sigma " + std::to_string(it + 1) + ": ");
      *final = Adjust(block, options, *sub);
      ++out.iterations;
    }
    if (out.iterations == 0) converge();
  } catch (const Cancelled&) {
    block = backup;
    throw;
  }
  out.estimated_tie_sigma_px = MedianTieSigma(block);
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "variance components: tie sigma %.3f px (stated %.3f px, redundancy %.0f, %d "
                "re-adjustments), sigma0 %.3f",
                out.estimated_tie_sigma_px, out.stated_tie_sigma_px, out.tie_redundancy,
                out.iterations, final->sigma0);
  LogInfo(buf);
  return out;
}

}  // namespace aerotri::adjust
