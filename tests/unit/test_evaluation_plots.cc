// core/pipeline/evaluation: the per-image residual list and the plot scales that the GUI's
// Adjustment tab and report.html both draw, on hand-built inputs with known answers.

#include <gtest/gtest.h>

#include <cmath>

#include "core/adjust/block.h"
#include "core/pipeline/evaluation.h"

using namespace aerotri;
using namespace aerotri::pipeline;

namespace {

// Two nadir cameras 100 m above a point at the origin (f = 1000 px: the point projects to the
// principal point (500, 400)); each observation is measured `offset` away from the projection,
// so its residual (predicted - measured) is -offset.
adjust::Block TwoImageBlock() {
  adjust::Block b;
  b.sensors.push_back(adjust::Sensor::FromIntrinsics("s", Intrinsics::Ideal(1001, 801, 1000)));
  for (const char* name : {"a", "b"}) {
    adjust::Camera c;
    c.name = name;
    c.sensor = 0;
    Pose p;
    p.C = Eigen::Vector3d(0, 0, 100);
    p.R_cam_from_world = Eigen::Vector3d(1, -1, -1).asDiagonal();
    c.SetPose(p);
    b.cameras.push_back(c);
  }
  for (int i = 0; i < 4; ++i) b.points.push_back(adjust::Point());
  b.points[3].active = false;  // a removed tie point
  auto observe = [&](int camera, int point, Eigen::Vector2d offset, bool active) {
    adjust::Observation o;
    o.camera = camera;
    o.point = point;
    o.pixel = Eigen::Vector2d(500, 400) + offset;
    o.active = active;
    b.observations.push_back(o);
  };
  // Image a: residuals (-3, -4) and (3, 4): RMS 5, max 5, mean 0; one removed observation.
  observe(0, 0, {3, 4}, true);
  observe(0, 1, {-3, -4}, true);
  observe(0, 2, {50, 50}, false);
  // Image b: residuals (-1, 0), (-1, 0): RMS 1, mean (-1, 0); one observation of a removed point.
  observe(1, 0, {1, 0}, true);
  observe(1, 1, {1, 0}, true);
  observe(1, 3, {9, 9}, true);
  return b;
}

}  // namespace

TEST(EvaluationPlots, PerImageResidualsWorstFirst) {
  const std::vector<ImageResiduals> im = EvaluateImages(TwoImageBlock());
  ASSERT_EQ(im.size(), 2u);
  EXPECT_EQ(im[0].camera, 0);
  EXPECT_EQ(im[0].observations, 2u);
  EXPECT_EQ(im[0].removed, 1u);
  EXPECT_NEAR(im[0].rms, 5.0, 1e-6);
  EXPECT_NEAR(im[0].max, 5.0, 1e-6);
  EXPECT_NEAR(im[0].mean.norm(), 0.0, 1e-6);
  EXPECT_EQ(im[1].camera, 1);
  EXPECT_EQ(im[1].observations, 2u);
  EXPECT_EQ(im[1].removed, 1u);
  EXPECT_NEAR(im[1].rms, 1.0, 1e-6);
  EXPECT_NEAR(im[1].mean.x(), -1.0, 1e-6);
  EXPECT_NEAR(im[1].mean.y(), 0.0, 1e-6);
}

// 1000 values |1..1000|: the 0.995 quantile is the 996th smallest, 996.
TEST(EvaluationPlots, ScatterLimitIsTheQuantileOfTheLargerComponent) {
  std::vector<double> dx, dy;
  for (int i = 1; i <= 1000; ++i) {
    dx.push_back(i % 2 ? i : 0.5);    // odd values in x
    dy.push_back(i % 2 ? -0.5 : -i);  // even values in y, negative
  }
  EXPECT_DOUBLE_EQ(ScatterLimit(dx, dy), 996.0);
  EXPECT_DOUBLE_EQ(ScatterLimit(dx, dy, 0.5), 501.0);
  EXPECT_EQ(ScatterLimit({}, {}), 0.0);
}

// 2 x 1 tiles over a 200 x 50 image: tiles of 100 x 50 px; the longest mean (3, 4) is drawn
// 0.45 x 50 px long. Empty tiles do not count.
TEST(EvaluationPlots, TileArrowScaleFitsTheLongestMeanInItsTile) {
  ReprojectionEvaluation e;
  e.tiles_x = 2;
  e.tiles_y = 1;
  e.tiles = {{0, 0, 3, Eigen::Vector2d(3, 4)}, {1, 0, 0, Eigen::Vector2d(30, 40)}};
  const ArrowScale a = TileArrowScale(e, 200, 50);
  EXPECT_DOUBLE_EQ(a.longest, 5.0);
  EXPECT_NEAR(a.scale * a.longest, kTileArrowFraction * 50, 1e-12);
  e.tiles.clear();
  EXPECT_EQ(TileArrowScale(e, 200, 50).scale, 1.0);
}

// Points spread 100 m east, largest horizontal error 5 cm: 0.12 x 100 m / 0.05 m = 240.
TEST(EvaluationPlots, PlanArrowScaleFitsTheLongestErrorInTheBlock) {
  const ArrowScale a =
      PlanArrowScale({{-50, 0}, {50, 10}, {0, 80}}, {{0.03, 0.04}, {0.01, 0}, {0, -0.02}});
  EXPECT_DOUBLE_EQ(a.longest, 0.05);
  EXPECT_NEAR(a.scale, 240.0, 1e-9);
  // A single point: the extent is at least 1 m.
  EXPECT_NEAR(PlanArrowScale({{7, 7}}, {{0.5, 0}}).scale, 0.12 / 0.5, 1e-12);
}
