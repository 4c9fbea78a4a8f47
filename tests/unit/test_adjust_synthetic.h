#pragma once
// A small synthetic nadir block with known truth for the adjustment tests: strips of cameras
// over undulating ground, GPS/INS measurements through the mounting model of
// core/camera/mounting.h, tie points, GCPs and check points projected with noise.

#include <Eigen/Geometry>
#include <random>
#include <utility>

#include "core/adjust/block.h"
#include "core/camera/attitude.h"
#include "core/camera/mounting.h"
#include "core/sfm/triangulation.h"

namespace aerotri::test {

// Random vectors drawn in a fixed order: z, y, x (and y, x), the order GCC evaluated the former
// Vector3d(n(rng), n(rng), n(rng)) in, so GCC's data stay as they were. The order of function
// arguments is unspecified: a clang build drew x, y, z and adjusted other data.
template <class Dist, class Gen>
Eigen::Vector3d Draw3(Dist& d, Gen& g) {
  const double z = d(g);
  const double y = d(g);
  const double x = d(g);
  return {x, y, z};
}
template <class Dist, class Gen>
Eigen::Vector2d Draw2(Dist& d, Gen& g) {
  const double y = d(g);
  const double x = d(g);
  return {x, y};
}

// ENU from NED for a small block around the origin (no meridian convergence).
inline Eigen::Matrix3d EnuFromNed() {
  Eigen::Matrix3d R;
  R << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  return R;
}

struct SynthOptions {
  int strips = 3;
  int per_strip = 6;
  double height = 300.0;     // flying height above ground, m
  double base = 60.0;        // along-strip spacing, m
  double strip_gap = 110.0;  // across-strip spacing, m
  int width = 3000, height_px = 2000;
  double f_px = 3000.0;
  int tie_points = 400;
  int gcps = 6;
  int cps = 12;
  double noise_px = 0.0;
  double gps_sigma = 0.05;                             // m, used for noise and for the prior sigma
  double ins_sigma_deg = 0.005;                        // deg
  bool noisy_priors = true;                            // add noise to GPS/INS at their sigma
  Eigen::Vector3d gps_bias = Eigen::Vector3d::Zero();  // injected into the measurements
  Eigen::Vector3d boresight_deg = Eigen::Vector3d::Zero();
  Eigen::Vector3d lever_arm_gps_ins{0.1, -0.2, -1.5};
  Eigen::Vector3d lever_arm_ins_cam{0.05, 0.1, 0.2};
  double gcp_sigma = 0.0;         // 0: fixed
  double outlier_fraction = 0.0;  // fraction of tie observations displaced by 10..40 px
  unsigned seed = 1;
};

struct Synth {
  adjust::Block block;  // observations + measured priors, states = truth
  std::vector<Pose> true_poses;
  std::vector<Eigen::Vector3d> true_points;
  Mounting true_mounting;
  std::vector<char> outlier_obs;  // per observation: was displaced
};

inline Synth MakeSynth(const SynthOptions& o) {
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Synth s;
  adjust::Block& b = s.block;
  const Intrinsics k = Intrinsics::Ideal(o.width, o.height_px, o.f_px);
  b.sensors.push_back(adjust::Sensor::FromIntrinsics("cam", k));
  s.true_mounting.lever_arm_gps_ins = o.lever_arm_gps_ins;
  s.true_mounting.lever_arm_ins_cam = o.lever_arm_ins_cam;
  s.true_mounting.boresight_deg = o.boresight_deg;
  b.mounting = s.true_mounting;
  b.mounting.boresight_deg.setZero();  // the prior knows no boresight
  b.mounting_prior = b.mounting;
  b.gps_bias = {Eigen::Vector3d::Zero()};
  b.gps_bias_prior = {Eigen::Vector3d::Zero()};
  b.gps_drift.assign(o.strips, Eigen::Vector3d::Zero());
  b.strip_t0.assign(o.strips, 0.0);

  const Eigen::Matrix3d R_enu_ned = EnuFromNed();
  auto ground = [](double x, double y) { return 8.0 * std::sin(x / 90.0) * std::cos(y / 70.0); };
  double t = 0;
  for (int st = 0; st < o.strips; ++st) {
    b.strip_t0[st] = t;
    for (int i = 0; i < o.per_strip; ++i, t += 5.0) {
      const bool back = st % 2 == 1;
      const int along = back ? o.per_strip - 1 - i : i;
      const double x = (along - 0.5 * (o.per_strip - 1)) * o.base;
      const double y = (st - 0.5 * (o.strips - 1)) * o.strip_gap;
      // Flight along +x (heading 90 deg) or back (270 deg); small attitude wobble.
      RollPitchHeading rph{0.8 * std::sin(1.3 * i + st), 0.6 * std::cos(0.7 * i),
                           back ? 270.0 : 90.0};
      rph.heading_deg += 1.5 * std::sin(0.9 * i + 2 * st);
      const Eigen::Matrix3d R_world_from_ins = R_enu_ned * R_ned_from_body(rph);
      Pose pose;
      pose.R_cam_from_world = s.true_mounting.R_cam_from_ins() * R_world_from_ins.transpose();
      pose.C = {x + 2.0 * std::sin(i + st), y + 3.0 * std::cos(0.5 * i),
                o.height + 2.0 * std::sin(0.3 * i)};
      s.true_poses.push_back(pose);

      adjust::Camera cam;
      cam.name = "IMG_" + std::to_string(st) + "_" + std::to_string(i);
      cam.time = t;
      GpsErrorModel gps;
      gps.bias = o.gps_bias;
      const NavMeasurement m = PredictNavMeasurement(pose, s.true_mounting, gps, t, R_enu_ned);
      adjust::GpsObservation g;
      g.antenna = m.antenna;
      if (o.noisy_priors) g.antenna += o.gps_sigma * Draw3(n01, rng);
      g.sigma = Eigen::Vector3d::Constant(o.gps_sigma);
      g.flight = 0;
      g.strip = st;
      cam.gps = g;
      adjust::InsObservation ins;
      Eigen::Matrix3d R_meas = R_world_from_ins;
      if (o.noisy_priors) {
        const Eigen::Vector3d e = o.ins_sigma_deg * Draw3(n01, rng);
        R_meas = R_meas * RotationFromVectorDeg(e);
      }
      ins.R_world_from_ins = R_meas;
      ins.sigma_deg = Eigen::Vector3d::Constant(o.ins_sigma_deg);
      cam.ins = ins;
      cam.SetPose(pose);
      b.cameras.push_back(cam);
    }
  }

  // Points: ties, then GCPs, then CPs, spread over the block footprint.
  const double half_x = 0.5 * (o.per_strip - 1) * o.base + 60,
               half_y = 0.5 * (o.strips - 1) * o.strip_gap + 40;
  auto add_point = [&](adjust::PointKind kind, const std::string& id, double x, double y) {
    const Eigen::Vector3d X(x, y, ground(x, y));
    adjust::Point p;
    p.kind = kind;
    p.id = id;
    p.X = X;
    p.known = X;
    p.sigma = Eigen::Vector3d::Constant(o.gcp_sigma);
    const int index = int(b.points.size());
    int views = 0;
    for (size_t c = 0; c < s.true_poses.size(); ++c) {
      const auto px = ProjectPoint(k, s.true_poses[c], X);
      if (!px || !k.Contains(*px, 5.0)) continue;
      adjust::Observation ob;
      ob.camera = int(c);
      ob.point = index;
      ob.pixel = *px + o.noise_px * Draw2(n01, rng);
      ob.sigma_px = o.noise_px > 0 ? o.noise_px : 1.0;
      bool outlier = false;
      if (kind == adjust::PointKind::kTie && u01(rng) < o.outlier_fraction) {
        const double a = 2 * M_PI * u01(rng), r = 10 + 30 * u01(rng);
        ob.pixel += r * Eigen::Vector2d(std::cos(a), std::sin(a));
        outlier = true;
      }
      b.observations.push_back(ob);
      s.outlier_obs.push_back(outlier);
      ++views;
    }
    b.points.push_back(p);
    s.true_points.push_back(X);
    return views;
  };
  // A point's plan position: y is drawn before x, the order in which GCC evaluated the former
  // call arguments (unspecified in C++; clang went left to right and adjusted other data).
  auto draw_xy = [&](double fraction) {
    const double y = (2 * u01(rng) - 1) * half_y * fraction;
    const double x = (2 * u01(rng) - 1) * half_x * fraction;
    return std::pair{x, y};
  };
  for (int i = 0; i < o.tie_points; ++i) {
    const auto [x, y] = draw_xy(0.9);
    add_point(adjust::PointKind::kTie, "", x, y);
  }
  // GCPs on a ring around the block, CPs inside.
  for (int i = 0; i < o.gcps; ++i) {
    const double a = 2 * M_PI * i / o.gcps + 0.3;
    add_point(adjust::PointKind::kGcp, std::string("G").append(std::to_string(i)),
              0.75 * half_x * std::cos(a), 0.75 * half_y * std::sin(a));
  }
  for (int i = 0; i < o.cps; ++i) {
    const auto [x, y] = draw_xy(0.6);
    add_point(adjust::PointKind::kCheck, std::string("C").append(std::to_string(i)), x, y);
  }
  return s;
}

// Initial state from the measured priors: poses from GPS/INS through the prior mounting,
// points triangulated from those poses (what the pipeline does before the adjustment).
inline void InitialiseFromPriors(adjust::Block& b) {
  for (adjust::Camera& c : b.cameras) {
    NavMeasurement m;
    m.antenna = c.gps->antenna;
    m.time = c.time;
    m.R_ned_from_body = EnuFromNed().transpose() * c.ins->R_world_from_ins;
    GpsErrorModel gps;
    gps.bias = b.gps_bias[0];
    const Pose p = PoseFromNavMeasurement(m, b.mounting, gps, EnuFromNed());
    c.SetPose(p);
    c.measured = p;
  }
  const auto by_point = b.ObservationsByPoint();
  const Intrinsics k = b.sensors[0].Current();
  std::vector<Pose> poses;
  for (const auto& c : b.cameras) poses.push_back(c.pose());
  for (size_t p = 0; p < b.points.size(); ++p) {
    std::vector<sfm::ViewObservation> views;
    for (int o : by_point[p])
      views.push_back({&k, &poses[b.observations[o].camera], b.observations[o].pixel});
    sfm::TriangulationOptions opt;
    opt.min_angle_deg = 0;
    const auto r = sfm::TriangulatePoint(views, opt);
    if (r.ok())
      b.points[p].X = r.X;
    else
      b.points[p].active = b.points[p].kind != adjust::PointKind::kTie;
  }
}

}  // namespace aerotri::test
