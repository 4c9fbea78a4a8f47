#include "core/pipeline/stages.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "core/camera/attitude.h"
#include "core/dem/raster.h"
#include "core/util/error.h"
#include "core/util/log.h"
#include "core/util/strings.h"

namespace aerotri::pipeline {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

std::optional<std::vector<int>> BlockOptions::DistortionIndices() const {
  std::vector<int> out;
  for (const std::string& t : Split(distortion_terms, ",")) {
    const std::string n = Trim(t);
    if (n.empty()) continue;
    const int i = n == "k1"   ? kK1
                  : n == "k2" ? kK2
                  : n == "k3" ? kK3
                  : n == "p1" ? kP1
                  : n == "p2" ? kP2
                              : -1;
    if (i < 0) return std::nullopt;
    out.push_back(i);
  }
  return out;
}

std::vector<std::string> BlockOptions::Check() const {
  std::vector<std::string> p;
  if (!DistortionIndices())
    p.push_back("distortion_terms must list names from k1, k2, k3, p1, p2 (got '" +
                distortion_terms + "')");
  if (gps_sigma_m && !(gps_sigma_m->minCoeff() > 0 && gps_sigma_m->allFinite()))
    p.push_back("gps_sigma_m must be positive");
  if (attitude_sigma_deg &&
      !(attitude_sigma_deg->minCoeff() > 0 && attitude_sigma_deg->allFinite()))
    p.push_back("attitude_sigma_deg must be positive");
  return p;
}

std::vector<std::string> TriangulationStageOptions::Check() const {
  auto p = tracks.Check();
  for (auto& s : triangulation.Check()) p.push_back(s);
  if (!(tie_sigma_px > 0)) p.push_back("tie_sigma_px must be positive");
  return p;
}

std::vector<std::string> AdjustmentStageOptions::Check() const {
  auto p = adjust.Check();
  for (auto& s : outliers.Check()) p.push_back(s);
  for (auto& s : variance_components.Check()) p.push_back(s);
  return p;
}

void InitialiseBlock(const Project& project, const BlockOptions& options, PipelineState& state) {
  if (auto p = options.Check(); !p.empty())
    throw InputError(Location{"", 0, "block options"}, p.front());
  state.georef = std::make_shared<const geo::Georeference>(project.crs, ProjectOrigin(project));
  const geo::Georeference& georef = *state.georef;
  adjust::Block& b = state.block;
  b = adjust::Block();
  std::map<std::string, int> sensor_index;
  for (const Sensor& s : project.sensors) {
    sensor_index[s.id] = int(b.sensors.size());
    adjust::Sensor as = adjust::Sensor::FromIntrinsics(s.id, s.intrinsics);
    as.fixed[kF] = !options.estimate_focal;
    as.fixed[kCx] = as.fixed[kCy] = !options.estimate_principal_point;
    for (int i : {kK1, kK2, kK3, kP1, kP2}) as.fixed[i] = true;
    if (options.estimate_distortion) {
      const std::vector<int> free = options.DistortionIndices().value_or(std::vector<int>{});
      for (int i : free) as.fixed[i] = false;
    }
    b.sensors.push_back(as);
  }
  b.mounting = project.mounting;
  b.mounting_prior = project.mounting;
  // Groups: strips / flights, in order of first appearance.
  std::map<std::string, int> group_index;
  for (const Image& im : project.images)
    if (!im.group.empty()) group_index.emplace(im.group, int(group_index.size()));
  const int groups = std::max<int>(1, int(group_index.size()));
  b.gps_bias.assign(options.gps_bias_per_group ? groups : 1, Eigen::Vector3d::Zero());
  b.gps_bias_prior = b.gps_bias;
  if (options.drift_per_group) {
    b.gps_drift.assign(groups, Eigen::Vector3d::Zero());
    b.strip_t0.assign(groups, std::numeric_limits<double>::infinity());
  }

  const std::vector<int> camera_groups = CameraGroupIndices(project);
  state.has_pose.assign(project.images.size(), 0);
  for (size_t i = 0; i < project.images.size(); ++i) {
    const Image& im = project.images[i];
    adjust::Camera cam;
    cam.name = im.name;
    auto sit = sensor_index.find(im.sensor);
    if (sit == sensor_index.end())
      throw InputError(Location{project.file.string(), 0, "image '" + im.name + "'"},
                       "names unknown sensor '" + im.sensor + "'");
    cam.sensor = sit->second;
    cam.time = im.time.value_or(0.0);
    const int group = im.group.empty() ? -1 : group_index[im.group];  // strip / flight
    cam.group = camera_groups[i];  // rigid (rig, sweep) only: the group term's relative poses
    const auto pose = MeasuredPose(project, im, georef);
    if (pose) {
      cam.SetPose(*pose);
      cam.measured = *pose;
      state.has_pose[i] = 1;
    }
    const auto antenna = MeasuredAntennaEnu(im, georef);
    if (options.use_gps && antenna && im.gps) {
      adjust::GpsObservation g;
      g.antenna = *antenna;
      g.sigma = options.gps_sigma_m.value_or(im.gps->sigma).cwiseMax(1e-4);
      g.flight = options.gps_bias_per_group ? std::max(group, 0) : 0;
      if (options.drift_per_group) {
        g.strip = std::max(group, 0);
        b.strip_t0[g.strip] = std::min(b.strip_t0[g.strip], cam.time);
      }
      cam.gps = g;
    }
    if (options.use_attitude && im.attitude && pose && antenna) {
      adjust::InsObservation ins;
      if (im.attitude->rph)
        ins.R_world_from_ins =
            georef.R_enu_from_local_ned(*antenna) * R_ned_from_body(*im.attitude->rph);
      else  // omega/phi/kappa: the camera attitude, through the prior mounting
        ins.R_world_from_ins = pose->R_cam_from_world.transpose() * b.mounting.R_cam_from_ins();
      ins.sigma_deg = options.attitude_sigma_deg.value_or(im.attitude->sigma_deg).cwiseMax(1e-5);
      cam.ins = ins;
    }
    b.cameras.push_back(cam);
  }
  for (double& t0 : b.strip_t0)
    if (!std::isfinite(t0)) t0 = 0;

  // Control points with their observations.
  for (const ControlPoint& cp : project.control_points) {
    adjust::Point p;
    p.kind = cp.type == PointType::kGcp ? adjust::PointKind::kGcp : adjust::PointKind::kCheck;
    p.id = cp.id;
    p.known = georef.MapToEnu(cp.xyz);
    p.X = p.known;
    p.sigma = cp.sigma;
    const int index = int(b.points.size());
    for (const Observation& o : cp.observations) {
      const Image* im = project.FindImage(o.image);
      if (!im)
        throw InputError(Location{project.file.string(), 0, "control point '" + cp.id + "'"},
                         "observation names unknown image '" + o.image + "'");
      const int c = int(im - project.images.data());
      if (!state.has_pose[c]) continue;
      adjust::Observation ob;
      ob.camera = c;
      ob.point = index;
      ob.pixel = o.px;
      ob.sigma_px = o.sigma_px > 0 ? o.sigma_px : 1.0;
      b.observations.push_back(ob);
    }
    b.points.push_back(p);
  }
}

TriangulationSummary run_triangulation(const Project& project, Workspace& workspace,
                                       const Correspondences& corr,
                                       const TriangulationStageOptions& options,
                                       PipelineState& state, Progress& progress) {
  (void)workspace;  // the tracks go into state.tracks; SaveRun stores them with the run
  if (auto p = options.Check(); !p.empty())
    throw InputError(Location{"", 0, "triangulation options"}, p.front());
  const auto t0 = std::chrono::steady_clock::now();
  TriangulationSummary out;
  adjust::Block& b = state.block;
  if (corr.keypoints.size() != b.cameras.size())
    throw InternalError("run_triangulation: correspondences do not match the project images");
  progress.Report(0.0, "tracks");
  const std::vector<sfm::Track> tracks = sfm::BuildTracks(corr.pairs, options.tracks, &out.tracks);
  std::vector<Intrinsics> k;
  for (const auto& s : b.sensors) k.push_back(s.Current());
  std::vector<Pose> poses;
  for (const auto& c : b.cameras) poses.push_back(c.pose());

  // Work on a copy so that cancellation leaves the state untouched.
  std::vector<adjust::Point> points;
  std::vector<adjust::Observation> observations;
  std::vector<Workspace::Track> stored;
  out.rejected_by_status.assign(6, 0);
  size_t obs_total = 0;
  for (size_t t = 0; t < tracks.size(); ++t) {
    if (t % 2000 == 0) {
      progress.Report(double(t) / double(tracks.size()), "triangulating tracks");
      progress.ThrowIfCancelled();
    }
    std::vector<sfm::ViewObservation> views;
    std::vector<const sfm::FeatureRef*> refs;
    for (const sfm::FeatureRef& f : tracks[t].features) {
      if (f.image < 0 || size_t(f.image) >= b.cameras.size() || !state.has_pose[f.image]) continue;
      if (f.feature < 0 || size_t(f.feature) >= corr.keypoints[f.image].size())
        throw InternalError("run_triangulation: match names a missing keypoint");
      views.push_back(
          {&k[b.cameras[f.image].sensor], &poses[f.image], corr.keypoints[f.image][f.feature]});
      refs.push_back(&f);
    }
    const sfm::TriangulatedPoint r = sfm::TriangulatePoint(views, options.triangulation);
    if (!r.ok()) {
      ++out.rejected;
      out.rejected_by_status[size_t(r.status)]++;
      continue;
    }
    adjust::Point p;
    p.X = r.X;
    const int index = int(b.points.size() + points.size());
    Workspace::Track st;
    for (const sfm::FeatureRef* f : refs) {
      adjust::Observation ob;
      ob.camera = f->image;
      ob.point = index;
      ob.pixel = corr.keypoints[f->image][f->feature];
      ob.sigma_px = options.tie_sigma_px;
      observations.push_back(ob);
      st.push_back({project.images[f->image].name, uint32_t(f->feature)});
    }
    obs_total += refs.size();
    points.push_back(p);
    stored.push_back(std::move(st));
  }
  out.triangulated = points.size();
  out.mean_observations_per_point = points.empty() ? 0 : double(obs_total) / double(points.size());
  b.points.insert(b.points.end(), points.begin(), points.end());
  b.observations.insert(b.observations.end(), observations.begin(), observations.end());
  out.time_s = Seconds(t0);
  nlohmann::json rec = {{"tracks", out.tracks.tracks},
                        {"conflicting", out.tracks.conflicting},
                        {"triangulated", out.triangulated},
                        {"rejected", out.rejected},
                        {"method", corr.method},
                        {"time_s", out.time_s}};
  if (!corr.from_truth) state.tracks = std::move(stored);
  state.stage_log.emplace_back("triangulation", rec.dump());
  progress.Report(1.0, "triangulation done");
  return out;
}

}  // namespace aerotri::pipeline
