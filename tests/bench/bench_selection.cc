// Benchmark: pose-based view selection for regular blocks (strips at 80 % forward / 60 % side
// overlap, 1000 x 800 px, f = 900 px, 1000 m above the terrain), generated here from poses only,
// for the ground plane and a synthetic rolling DEM. Prints one line per block size and checks
// the 10k target (< 30 s per scene). Sizes: AEROTRI_BENCH_SIZES="1000,2500,5000,10000".

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>

#include "core/dem/raster.h"
#include "core/dem/surface.h"
#include "core/selection/selection.h"
#include "core/util/strings.h"

using namespace aerotri;
using namespace aerotri::selection;

namespace {

const Intrinsics kCam = Intrinsics::Ideal(1000, 800, 900.0);
constexpr double kHeight = 1000.0;  // above the mean terrain

double Terrain(double x, double y) {
  return 150.0 * std::sin(x / 1500.0) * std::cos(y / 2000.0) +
         60.0 * std::sin(x / 700.0 + y / 900.0);
}

struct Block {
  std::vector<SelectionCamera> cameras;
  dem::EnuBox box;
};

// Strips along north; image x (1000 px) across track, y (800 px) along track.
Block MakeBlock(int n) {
  const int strips = static_cast<int>(std::round(std::sqrt(n)));
  const int per_strip = (n + strips - 1) / strips;
  const double across = 1000 * kHeight / 900, along = 800 * kHeight / 900;
  const double base = 0.2 * along, spacing = 0.4 * across;  // 80 % / 60 %
  std::mt19937 rng(42);
  std::normal_distribution<double> pos(0, 3), ang(0, 0.01);  // 3 m, ~0.6 deg
  Block b;
  for (int s = 0; s < strips && static_cast<int>(b.cameras.size()) < n; ++s) {
    for (int k = 0; k < per_strip && static_cast<int>(b.cameras.size()) < n; ++k) {
      // Alternate flight direction per strip (heading 0 / 180 deg).
      const double sign = (s % 2 == 0) ? 1.0 : -1.0;
      Pose p;
      p.C = Eigen::Vector3d(s * spacing + pos(rng), k * base + pos(rng), kHeight + pos(rng));
      Eigen::Matrix3d R;
      R << sign, 0, 0, 0, -sign, 0, 0, 0, -1;
      const Eigen::Vector3d aa(ang(rng), ang(rng), ang(rng));
      p.R_cam_from_world = Eigen::AngleAxisd(aa.norm(), aa.normalized()).toRotationMatrix() * R;
      b.cameras.push_back({kCam, p});
      b.box.extend(p.C.head<2>().eval());
    }
  }
  return b;
}

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::vector<int> Sizes() {
  const char* env = std::getenv("AEROTRI_BENCH_SIZES");
  std::vector<int> out;
  for (const auto& s : Split(env ? env : "1000,2500,5000,10000", ","))
    if (auto v = ParseInt(s)) out.push_back(static_cast<int>(*v));
  return out;
}

}  // namespace

TEST(BenchSelection, RegularBlocks) {
  std::printf("%8s %6s %9s %9s %9s %9s %9s %9s\n", "cameras", "scene", "tin_s", "views_s",
              "pairs_s", "total_s", "cands", "pairs");
  for (int n : Sizes()) {
    const Block block = MakeBlock(n);
    {
      const double t0 = Now();
      const SelectionResult r = SelectViews(block.cameras, Scene::Plane(0.0), {}, Progress::Null());
      const double t = Now() - t0;
      std::printf("%8d %6s %9.2f %9.2f %9.2f %9.2f %9zu %9zu\n", n, "plane", 0.0, r.seconds_views,
                  r.seconds_pairs, t, r.candidates, r.pairs.size());
      std::fflush(stdout);
      if (n >= 10000) {
        EXPECT_LT(t, 30.0);
      }
      EXPECT_GT(r.pairs.size(), static_cast<size_t>(n) * 3);
    }
    {
      const double t0 = Now();
      const dem::EnuBox box(block.box.min() - Eigen::Vector2d(1500, 1500),
                            block.box.max() + Eigen::Vector2d(1500, 1500));
      const dem::DemGrid grid = dem::DemGrid::FromFunction(box, 90.0, Terrain);
      const dem::DemSurface surface = dem::DemSurface::FromGrid(grid, {}, Progress::Null());
      const double t_tin = Now() - t0;
      const double t1 = Now();
      const SelectionResult r =
          SelectViews(block.cameras, Scene::Dem(surface), {}, Progress::Null());
      const double t = Now() - t1;
      std::printf("%8d %6s %9.2f %9.2f %9.2f %9.2f %9zu %9zu  (%zu faces)\n", n, "dem", t_tin,
                  r.seconds_views, r.seconds_pairs, t, r.candidates, r.pairs.size(),
                  surface.num_faces());
      std::fflush(stdout);
      if (n >= 10000) {
        EXPECT_LT(t, 30.0);
      }
      EXPECT_GT(r.pairs.size(), static_cast<size_t>(n) * 3);
    }
  }
}
