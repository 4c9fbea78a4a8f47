// The single-ray cut of a control-point suggestion with the project's DEM (core/pipeline/
// suggestions.h, core/sfm/point_suggestion.h), against closed-form geometry: a DEM that is a
// tilted plane z = a + b x + c y (its TIN is the plane exactly), an oblique camera with a
// distorted lens that sees the point once, and a second camera whose suggested pixel must be the
// projection of the analytic ray-plane intersection. The plane at the (here wrong) surveyed
// height gives a measurably different answer, and is used only where the ray misses the DEM.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/dem/raster.h"
#include "core/dem/surface.h"
#include "core/pipeline/suggestions.h"

using namespace aerotri;

namespace {

constexpr double kA = 20.0, kB = 0.15, kC = -0.10;  // DEM: z = kA + kB x + kC y (ENU metres)

// A camera at C looking at `target` (camera y down, image rows towards -up).
sfm::SuggestionCamera LookAt(const std::string& name, const Eigen::Vector3d& C,
                             const Eigen::Vector3d& target) {
  sfm::SuggestionCamera cam;
  cam.image = name;
  cam.pose.C = C;
  const Eigen::Vector3d z = (target - C).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  cam.pose.R_cam_from_world.row(0) = x.transpose();
  cam.pose.R_cam_from_world.row(1) = y.transpose();
  cam.pose.R_cam_from_world.row(2) = z.transpose();
  cam.intrinsics = Intrinsics::Ideal(1200, 900, 1100.0);
  cam.intrinsics.k1 = -0.08;
  cam.intrinsics.k2 = 0.01;
  cam.intrinsics.p1 = 2e-4;
  return cam;
}

// The ray C + t d cut with the plane z = kA + dz + kB x + kC y, in closed form.
Eigen::Vector3d CutTiltedPlane(const Eigen::Vector3d& C, const Eigen::Vector3d& d, double dz = 0) {
  const Eigen::Vector3d n(-kB, -kC, 1.0);  // n . X = kA + dz on the plane
  const double t = (kA + dz - n.dot(C)) / n.dot(d);
  return C + t * d;
}

struct Fixture {
  std::vector<sfm::SuggestionCamera> cams;
  std::shared_ptr<const dem::DemSurface> surface;
  double sigma_z = 4.0;  // DEM, metres

  Fixture() {
    cams = {LookAt("oblique", {-350, 120, 420}, {40, -30, 25}),
            LookAt("second", {260, -180, 480}, {0, 0, 20})};
    dem::EnuBox box;
    box.extend(Eigen::Vector2d(-300, -300));
    box.extend(Eigen::Vector2d(300, 300));
    const dem::DemGrid grid = dem::DemGrid::FromFunction(
        box, 10.0, [](double x, double y) { return kA + kB * x + kC * y; });
    surface = std::make_shared<const dem::DemSurface>(
        dem::DemSurface::FromGrid(grid, dem::TinOptions{}, Progress::Null()));
  }
  // A control point observed once, in the oblique image at px; surveyed 30 m below the DEM there
  // (and off in plan, which the cut does not use).
  ControlPoint PointAt(const Eigen::Vector2d& px, Eigen::Vector3d* truth) const {
    const sfm::SuggestionCamera& c = cams[0];
    *truth = CutTiltedPlane(c.pose.C, PixelRay(c.intrinsics, c.pose, px));
    ControlPoint cp;
    cp.id = "P1";
    cp.observations = {{"oblique", px, 0.6}};
    cp.sigma = {0.02, 0.02, 0.05};
    return cp;
  }
};

}  // namespace

TEST(SuggestionsDem, SingleRayIsCutWithTheDemNotThePlane) {
  const Fixture f;
  Eigen::Vector3d X;
  const ControlPoint cp = f.PointAt({700.0, 380.0}, &X);
  const Eigen::Vector3d surveyed = X + Eigen::Vector3d(4, -3, -30);
  const sfm::CutSurface dem = pipeline::DemCutSurface(f.surface, f.sigma_z);

  const sfm::PointInput in = pipeline::SuggestionInput(cp, f.cams, surveyed, &dem);
  const sfm::PointPosition pos = sfm::LocatePoint(f.cams, in);
  ASSERT_EQ(pos.source, sfm::PointSource::kSingleRay);
  EXPECT_EQ(pos.note, "1 observation, its ray cut with the DEM");
  EXPECT_LT((pos.enu - X).norm(), 1e-4) << pos.enu.transpose() << " vs " << X.transpose();

  const auto want = ProjectPoint(f.cams[1].intrinsics, f.cams[1].pose, X);
  ASSERT_TRUE(want);
  const std::vector<sfm::Suggestion> sug = sfm::SuggestInImages(f.cams, pos, in.observations);
  const sfm::Suggestion* second = nullptr;
  for (const auto& s : sug)
    if (s.image == "second") second = &s;
  ASSERT_TRUE(second);
  EXPECT_TRUE(second->inside);
  EXPECT_LT((second->px - *want).norm(), 0.05)
      << second->px.transpose() << " vs " << want->transpose();

  // The DEM needs no surveyed height.
  const sfm::PointPosition unsurveyed =
      sfm::LocatePoint(f.cams, pipeline::SuggestionInput(cp, f.cams, std::nullopt, &dem));
  ASSERT_EQ(unsurveyed.source, sfm::PointSource::kSingleRay);
  EXPECT_LT((unsurveyed.enu - X).norm(), 1e-4);

  // The plane at the surveyed height (no DEM given) puts the point elsewhere.
  const sfm::PointInput plane_in = pipeline::SuggestionInput(cp, f.cams, surveyed);
  const sfm::PointPosition plane_pos = sfm::LocatePoint(f.cams, plane_in);
  ASSERT_EQ(plane_pos.source, sfm::PointSource::kSingleRay);
  EXPECT_EQ(plane_pos.note,
            "1 observation, its ray cut with the plane at the surveyed height (no DEM)");
  EXPECT_NEAR(plane_pos.enu.z(), surveyed.z(), 1e-9);
  const auto plane_px = ProjectPoint(f.cams[1].intrinsics, f.cams[1].pose, plane_pos.enu);
  ASSERT_TRUE(plane_px);
  EXPECT_GT((*plane_px - *want).norm(), 20.0);
}

// The cut's covariance: the pixel (sigma_px per axis) and the DEM height (sigma_z) through the
// closed-form cut, differentiated numerically here: Sigma = s^2 J_u J_u^T + sz^2 J_h J_h^T.
// Its projection into the second image is J Sigma J^T, J the projection's derivative.
TEST(SuggestionsDem, SingleRayPrecisionMatchesTheClosedFormCut) {
  const Fixture f;
  const Eigen::Vector2d px(700.0, 380.0);
  Eigen::Vector3d X;
  const ControlPoint cp = f.PointAt(px, &X);
  const sfm::CutSurface dem = pipeline::DemCutSurface(f.surface, f.sigma_z);
  const sfm::PointInput in = pipeline::SuggestionInput(cp, f.cams, X, &dem);
  const sfm::PointPosition pos = sfm::LocatePoint(f.cams, in);
  ASSERT_EQ(pos.source, sfm::PointSource::kSingleRay);
  ASSERT_TRUE(pos.covariance);

  const sfm::SuggestionCamera& c = f.cams[0];
  const double s = cp.observations[0].sigma_px, h = 1e-3;
  Eigen::Matrix3d want = Eigen::Matrix3d::Zero();
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d dX;
    if (a < 2) {
      Eigen::Vector2d lo = px, hi = px;
      lo[a] -= h;
      hi[a] += h;
      dX = (CutTiltedPlane(c.pose.C, PixelRay(c.intrinsics, c.pose, hi)) -
            CutTiltedPlane(c.pose.C, PixelRay(c.intrinsics, c.pose, lo))) /
           (2 * h);
    } else {
      const Eigen::Vector3d d = PixelRay(c.intrinsics, c.pose, px);
      dX = (CutTiltedPlane(c.pose.C, d, h) - CutTiltedPlane(c.pose.C, d, -h)) / (2 * h);
    }
    want += (a < 2 ? s * s : f.sigma_z * f.sigma_z) * dX * dX.transpose();
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR((*pos.covariance)(i, j), want(i, j), 1e-4 * want.diagonal().maxCoeff())
          << i << "," << j;

  // In the second image: J Sigma J^T with J by central differences of the projection.
  const sfm::SuggestionCamera& b = f.cams[1];
  Eigen::Matrix<double, 2, 3> J;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d lo = X, hi = X;
    lo[a] -= h;
    hi[a] += h;
    J.col(a) = (*ProjectPoint(b.intrinsics, b.pose, hi) - *ProjectPoint(b.intrinsics, b.pose, lo)) /
               (2 * h);
  }
  const Eigen::Matrix2d want_px = J * want * J.transpose();
  const std::vector<sfm::Suggestion> sug = sfm::SuggestInImages(f.cams, pos, in.observations);
  for (const auto& g : sug) {
    if (g.image != "second") continue;
    ASSERT_TRUE(g.covariance_px);
    EXPECT_LT((*g.covariance_px - want_px).norm(), 1e-4 * want_px.norm());
    EXPECT_GT(g.sigma_px, 1.0);  // the DEM's 4 m show as pixels in an image with another view
  }
}

// A ray that misses the DEM (it is cut beyond the DEM's extent) falls back to the plane at the
// surveyed height, and the note says so.
TEST(SuggestionsDem, RayMissingTheDemFallsBackToThePlane) {
  const Fixture f;
  const sfm::SuggestionCamera& c = f.cams[0];
  // Towards the top of the oblique image: the ray meets the tilted plane beyond x = 300.
  const Eigen::Vector2d px(600.0, 20.0);
  Eigen::Vector3d X;
  const ControlPoint cp = f.PointAt(px, &X);
  ASSERT_GT(std::max(std::abs(X.x()), std::abs(X.y())), 300.0) << X.transpose();
  const Eigen::Vector3d surveyed(0, 0, 35.0);
  const sfm::CutSurface dem = pipeline::DemCutSurface(f.surface, f.sigma_z);
  const sfm::PointInput in = pipeline::SuggestionInput(cp, f.cams, surveyed, &dem);
  const sfm::PointPosition pos = sfm::LocatePoint(f.cams, in);
  ASSERT_EQ(pos.source, sfm::PointSource::kSingleRay);
  EXPECT_EQ(pos.note,
            "1 observation, its ray cut with the plane at the surveyed height (the ray misses the "
            "DEM)");
  const Eigen::Vector3d d = PixelRay(c.intrinsics, c.pose, px);
  const Eigen::Vector3d want = c.pose.C + (surveyed.z() - c.pose.C.z()) / d.z() * d;
  EXPECT_LT((pos.enu - want).norm(), 1e-6);
  ASSERT_TRUE(pos.covariance);
  EXPECT_NEAR(std::sqrt((*pos.covariance)(2, 2)), cp.sigma.z(), 1e-6);
}
