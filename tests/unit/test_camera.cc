// core/camera: projection, distortion round trips, attitude conventions, GPS/INS mounting.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/camera/attitude.h"
#include "core/camera/intrinsics.h"
#include "core/camera/mounting.h"
#include "core/camera/pose.h"
#include "core/geo/geodesy.h"
#include "core/geo/georeference.h"

using namespace aerotri;

namespace {
Intrinsics LargeFormat() {
  // 14430 x 9420 px, f = 100 mm, 7.2 um pixels; strong but realistic distortion.
  Intrinsics k = Intrinsics::FromMillimetres(14430, 9420, 100.0, 7.2);
  k.cx += 12.3;
  k.cy -= 7.9;
  k.skew = 0.2;
  k.k1 = -0.08;
  k.k2 = 0.02;
  k.k3 = -0.003;
  k.p1 = 2e-4;
  k.p2 = -1e-4;
  return k;
}
}  // namespace

TEST(Intrinsics, FocalLengthFromMillimetres) {
  const Intrinsics k = Intrinsics::FromMillimetres(14430, 9420, 100.0, 7.2);
  EXPECT_NEAR(k.f, 13888.888888888, 1e-6);
  EXPECT_DOUBLE_EQ(k.cx, 7214.5);
  EXPECT_TRUE(k.Check().empty());
}

TEST(Intrinsics, ProjectionMatchesPinholeWithoutDistortion) {
  const Intrinsics k = Intrinsics::Ideal(1000, 800, 500.0);
  const auto px = k.Project({1.0, -0.5, 2.0});
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x(), 499.5 + 250.0, 1e-12);
  EXPECT_NEAR(px->y(), 399.5 - 125.0, 1e-12);
  EXPECT_FALSE(k.Project({0, 0, -1}));
}

TEST(Intrinsics, DistortionRoundTripBetterThanMicroPixel) {
  const Intrinsics k = LargeFormat();
  double worst = 0;
  for (int y = 0; y < k.height; y += 157)
    for (int x = 0; x < k.width; x += 211) {
      const Eigen::Vector2d px(x, y);
      const Eigen::Vector2d back = k.NormalizedToPixel(k.PixelToNormalized(px));
      worst = std::max(worst, (back - px).norm());
      // Unproject + project is the same round trip through the ray.
      const auto again = k.Project(k.Unproject(px) * 37.0);
      ASSERT_TRUE(again);
      worst = std::max(worst, (*again - px).norm());
    }
  EXPECT_LT(worst, 1e-6);
}

TEST(Intrinsics, UndistortMovesCornersByTheRadialModel) {
  Intrinsics k = Intrinsics::Ideal(2000, 1000, 1000.0);
  k.k1 = -0.1;
  // An ideal point at normalised (0.8, 0): distorted x = 0.8 (1 - 0.1 * 0.64) = 0.7488.
  const Eigen::Vector2d distorted = k.NormalizedToPixel({0.8, 0.0});
  EXPECT_NEAR(distorted.x(), 999.5 + 748.8, 1e-9);
  const Eigen::Vector2d ideal = k.UndistortPixel(distorted);
  EXPECT_NEAR(ideal.x(), 999.5 + 800.0, 1e-6);
  EXPECT_NEAR(ideal.y(), 499.5, 1e-9);
}

TEST(Intrinsics, CheckNamesBadFields) {
  Intrinsics k = Intrinsics::Ideal(0, 100, -5.0);
  k.k1 = std::nan("");
  const auto problems = k.Check();
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("width"), std::string::npos);
}

TEST(Attitude, NadirOpkLooksDownWithImageTopNorth) {
  const Eigen::Matrix3d R = CameraRotationFromOpk({0, 0, 0}, Eigen::Matrix3d::Identity());
  Pose pose;
  pose.R_cam_from_world = R;
  EXPECT_LT((pose.ViewDirection() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  // Image y (down) points south; image x points east.
  EXPECT_LT((R.row(1).transpose() - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);
  EXPECT_LT((R.row(0).transpose() - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);
}

TEST(Attitude, OpkAndRphRoundTripsIncludingOblique) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const OmegaPhiKappa opk{u(rng) * 60, u(rng) * 89, u(rng) * 179.9};
    const OmegaPhiKappa back = OmegaPhiKappaFrom(R_grid_from_photo(opk));
    EXPECT_NEAR(back.omega_deg, opk.omega_deg, 1e-9);
    EXPECT_NEAR(back.phi_deg, opk.phi_deg, 1e-9);
    EXPECT_NEAR(back.kappa_deg, opk.kappa_deg, 1e-9);
    const RollPitchHeading rph{u(rng) * 179.9, u(rng) * 89, u(rng) * 179.9};
    const RollPitchHeading rb = RollPitchHeadingFrom(R_ned_from_body(rph));
    EXPECT_NEAR(rb.roll_deg, rph.roll_deg, 1e-9);
    EXPECT_NEAR(rb.pitch_deg, rph.pitch_deg, 1e-9);
    EXPECT_NEAR(rb.heading_deg, rph.heading_deg, 1e-9);
  }
  // Gimbal lock keeps the rotation even though the angles are not unique.
  const Eigen::Matrix3d R = R_grid_from_photo({30, 90, 10});
  EXPECT_LT(RotationAngleDeg(R_grid_from_photo(OmegaPhiKappaFrom(R)), R), 1e-6);
}

TEST(Attitude, ObliqueOmegaTiltsViewNorth) {
  // omega = 45 deg rotates the photo frame about grid east: the camera looks 45 deg off nadir
  // towards north (the -z photo axis rotates from down towards +y).
  Pose pose;
  pose.R_cam_from_world = CameraRotationFromOpk({45, 0, 0}, Eigen::Matrix3d::Identity());
  const Eigen::Vector3d v = pose.ViewDirection();
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
  EXPECT_NEAR(v.y(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(v.z(), -std::sqrt(0.5), 1e-12);
}

TEST(Attitude, LevelFlightNorthIsNadirOpkZero) {
  // INS level, heading north, default mounting: image top = forward = north, so OPK = 0.
  Mounting m;
  NavMeasurement nav;
  nav.R_ned_from_body = R_ned_from_body({0, 0, 0});
  const Pose pose = PoseFromNavMeasurement(nav, m, {}, geo::R_enu_from_ned());
  const OmegaPhiKappa opk =
      OpkFromCameraRotation(pose.R_cam_from_world, Eigen::Matrix3d::Identity());
  EXPECT_NEAR(opk.omega_deg, 0, 1e-12);
  EXPECT_NEAR(opk.phi_deg, 0, 1e-12);
  EXPECT_NEAR(opk.kappa_deg, 0, 1e-12);
  // Heading east (90 deg): the image top points east, kappa = -90 (clockwise from north).
  nav.R_ned_from_body = R_ned_from_body({0, 0, 90});
  const Pose east = PoseFromNavMeasurement(nav, m, {}, geo::R_enu_from_ned());
  EXPECT_NEAR(OpkFromCameraRotation(east.R_cam_from_world, Eigen::Matrix3d::Identity()).kappa_deg,
              -90, 1e-9);
}

TEST(Attitude, GridConvergenceOfOneDegreeSeparatesHeadingFromKappa) {
  // A block 2.9 deg east of the UTM 33 central meridian at 22 N: convergence ~ 1.09 deg. A
  // camera flying along grid north has INS heading = convergence, and kappa = 0 in the map CRS.
  const geo::UtmResult utm = geo::ToUtm(22.0, 17.9);
  const Eigen::Vector3d map(utm.easting, utm.northing, 2000.0);
  const geo::Georeference georef =
      geo::Georeference::AtMapPoint("EPSG:32633", {utm.easting - 20000, utm.northing, 0});
  const Eigen::Vector3d C = georef.MapToEnu(map);
  const Eigen::Matrix3d R_world_from_ned = georef.R_enu_from_local_ned(C);
  Mounting m;
  NavMeasurement nav;
  nav.antenna = C;
  nav.R_ned_from_body = R_ned_from_body({0, 0, utm.convergence_deg});
  const Pose pose = PoseFromNavMeasurement(nav, m, {}, R_world_from_ned);
  const OmegaPhiKappa opk =
      OpkFromCameraRotation(pose.R_cam_from_world, georef.R_enu_from_grid(map));
  EXPECT_GT(utm.convergence_deg, 1.0);
  EXPECT_NEAR(opk.omega_deg, 0, 1e-6);
  EXPECT_NEAR(opk.phi_deg, 0, 1e-6);
  EXPECT_NEAR(opk.kappa_deg, 0, 1e-6);
  // Ignoring convergence would be a 1 deg kappa error: the test can tell them apart.
  const OmegaPhiKappa wrong =
      OpkFromCameraRotation(pose.R_cam_from_world, Eigen::Matrix3d::Identity());
  EXPECT_GT(std::abs(wrong.kappa_deg), 0.9);
}

// ---- camera yaw/pitch/roll (drone gimbals; DJI, OpenSfM, OpenDroneMap)

TEST(CameraYpr, YawNinetyPitchThirtyLooksEastThirtyDegreesOffNadir) {
  // NED = ENU rotated: world ENU with R_enu_from_ned of the flat-earth frame.
  const Eigen::Matrix3d R = CameraRotationFromYpr({90, 30, 0}, geo::R_enu_from_ned());
  Pose pose;
  pose.R_cam_from_world = R;
  const double s = std::sin(30 * M_PI / 180), c = std::cos(30 * M_PI / 180);
  // Viewing direction: east and down, 30 deg from the vertical.
  EXPECT_LT((pose.ViewDirection() - Eigen::Vector3d(s, 0, -c)).norm(), 1e-12);
  // Image top (-camera y) points east and up, perpendicular to the view; image x points south.
  EXPECT_LT((-R.row(1).transpose() - Eigen::Vector3d(c, 0, s)).norm(), 1e-12);
  EXPECT_LT((R.row(0).transpose() - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
}

TEST(CameraYpr, NadirIsOpkZeroWithKappaMinusYaw) {
  // Pitch 0 = nadir; yaw clockwise from north, kappa counter-clockwise: kappa = -yaw.
  for (double yaw : {0.0, 37.0, -120.0}) {
    const Eigen::Matrix3d R = CameraRotationFromYpr({yaw, 0, 0}, geo::R_enu_from_ned());
    const OmegaPhiKappa opk = OpkFromCameraRotation(R, Eigen::Matrix3d::Identity());
    EXPECT_NEAR(opk.omega_deg, 0, 1e-9);
    EXPECT_NEAR(opk.phi_deg, 0, 1e-9);
    EXPECT_NEAR(opk.kappa_deg, -yaw, 1e-9);
  }
}

TEST(CameraYpr, PositiveRollTurnsTheViewToTheImageLeft) {
  // Image top north, roll +10: the view swings towards the image left = west.
  Pose pose;
  pose.R_cam_from_world = CameraRotationFromYpr({0, 0, 10}, geo::R_enu_from_ned());
  const Eigen::Vector3d v = pose.ViewDirection();
  EXPECT_NEAR(v.x(), -std::sin(10 * M_PI / 180), 1e-12);
  EXPECT_NEAR(v.y(), 0, 1e-12);
}

TEST(CameraYpr, IsTheInsModelWithTheDefaultMountingAndRoundTrips) {
  // Camera yaw/pitch/roll = INS roll/pitch/heading of the camera head through the default
  // nominal mounting, without boresight: the same rotation as PoseFromNavMeasurement.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const geo::Georeference georef("EPSG:32633", geo::Geodetic{47.0, 15.0, 0.0});
  const Eigen::Matrix3d R_enu_from_ned = georef.R_enu_from_local_ned({800, -300, 120});
  for (int i = 0; i < 100; ++i) {
    const CameraYawPitchRoll ypr{u(rng) * 179, 45 + u(rng) * 44, u(rng) * 20};
    const Eigen::Matrix3d R = CameraRotationFromYpr(ypr, R_enu_from_ned);
    NavMeasurement nav;
    nav.R_ned_from_body = R_ned_from_body({ypr.roll_deg, ypr.pitch_deg, ypr.yaw_deg});
    const Pose ins = PoseFromNavMeasurement(nav, Mounting{}, {}, R_enu_from_ned);
    EXPECT_LT((ins.R_cam_from_world - R).norm(), 1e-12);
    const CameraYawPitchRoll back = YprFromCameraRotation(R, R_enu_from_ned);
    EXPECT_NEAR(back.yaw_deg, ypr.yaw_deg, 1e-8);
    EXPECT_NEAR(back.pitch_deg, ypr.pitch_deg, 1e-8);
    EXPECT_NEAR(back.roll_deg, ypr.roll_deg, 1e-8);
  }
  EXPECT_EQ(R_cam_from_camera_head(), Mounting::DefaultNominal());
}

TEST(Mounting, ForwardAndInverseAreExactInverses) {
  Mounting m;
  m.lever_arm_gps_ins = {0.12, -0.3, -1.45};
  m.lever_arm_ins_cam = {0.05, 0.02, 0.25};
  m.boresight_deg = {0.1, -0.05, 0.08};
  GpsErrorModel gps;
  gps.bias = {0.3, -0.2, 0.5};
  gps.drift = {0.001, 0.0, -0.002};
  gps.t0 = 100.0;
  Pose pose;
  pose.C = {1234.5, -987.6, 1500.0};
  pose.R_cam_from_world = CameraRotationFromOpk({2.0, -1.5, 33.0}, Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d R_world_from_ned = geo::R_enu_from_ned();
  const NavMeasurement nav = PredictNavMeasurement(pose, m, gps, 160.0, R_world_from_ned);
  // Antenna sits |lever| away from the centre plus bias + drift * 60 s.
  const Eigen::Vector3d offset = nav.antenna - pose.C - gps.At(160.0);
  EXPECT_NEAR(offset.norm(), (m.lever_arm_gps_ins - m.lever_arm_ins_cam).norm(), 1e-12);
  const Pose back = PoseFromNavMeasurement(nav, m, gps, R_world_from_ned);
  EXPECT_LT((back.C - pose.C).norm(), 1e-9);
  EXPECT_LT(RotationAngleDeg(back.R_cam_from_world, pose.R_cam_from_world), 1e-9);
  // The boresight shows up as exactly its angle between INS-implied and true camera axes.
  Mounting no_bs = m;
  no_bs.boresight_deg.setZero();
  const Pose ignoring = PoseFromNavMeasurement(nav, no_bs, gps, R_world_from_ned);
  EXPECT_NEAR(RotationAngleDeg(ignoring.R_cam_from_world, pose.R_cam_from_world),
              m.boresight_deg.norm(), 1e-9);
}
