#include "core/synth/survey.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <optional>
#include <sstream>

#include "core/camera/attitude.h"
#include "core/dem/raster.h"
#include "core/geo/geodesy.h"
#include "core/project/project.h"
#include "core/project/truth_file.h"
#include "core/synth/noise.h"
#include "core/synth/survey_io.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"
#include "core/util/log.h"
#include "core/util/strings.h"

namespace aerotri::synth {
namespace {

// Three normal draws scaled per axis, drawn z, y, x: the order in which GCC evaluated the
// Vector3d(Normal(), Normal(), Normal()) this replaces, so surveys keep their numbers. The
// order of function arguments is unspecified (clang drew x, y, z: another survey).
Eigen::Vector3d NormalVector3(Rng& rng, const Eigen::Vector3d& sigma) {
  const double z = rng.Normal(sigma.z());
  const double y = rng.Normal(sigma.y());
  const double x = rng.Normal(sigma.x());
  return {x, y, z};
}

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string Problem(const std::string& field, double value, const char* rule) {
  std::ostringstream os;
  os << field << " " << rule << " (got " << value << ")";
  return os.str();
}

// The centre (lat, lon) of a DEM file, from its geotransform and CRS.
geo::Geodetic DemCentre(const std::string& path) {
  GDALAllRegister();
  std::unique_ptr<GDALDataset> ds(
      GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!ds) throw InputError(Location{path, 0, ""}, "GDAL cannot open the DEM");
  double gt[6];
  const OGRSpatialReference* srs = ds->GetSpatialRef();
  if (ds->GetGeoTransform(gt) != CE_None || !srs)
    throw InputError(Location{path, 0, ""}, "the DEM has no geotransform or no CRS");
  double x = gt[0] + 0.5 * ds->GetRasterXSize() * gt[1] + 0.5 * ds->GetRasterYSize() * gt[2];
  double y = gt[3] + 0.5 * ds->GetRasterXSize() * gt[4] + 0.5 * ds->GetRasterYSize() * gt[5];
  OGRSpatialReference src(*srs), wgs;
  src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  wgs.importFromEPSG(4326);
  wgs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&src, &wgs));
  if (!ct || !ct->Transform(1, &x, &y))
    throw InputError(Location{path, 0, ""}, "cannot transform the DEM centre to WGS84");
  return geo::Geodetic{y, x, 0.0};
}

// Footprint corners of an exposure on the plane z = z_plane (ENU xy); rays that do not reach
// the plane are cut at `max_range`.
void ExtendByFootprint(const Intrinsics& k, const Pose& pose, double z_plane, double max_range,
                       Box2* box) {
  for (double u : {-0.5, 0.5 * (k.width - 1), k.width - 0.5})
    for (double v : {-0.5, 0.5 * (k.height - 1), k.height - 0.5}) {
      const Eigen::Vector3d d = PixelRay(k, pose, {u, v});
      double t = d.z() < -1e-6 ? (z_plane - pose.C.z()) / d.z() : max_range;
      t = std::min(t, max_range);
      const Eigen::Vector3d p = pose.C + t * d;
      box->xmin = std::min(box->xmin, p.x());
      box->xmax = std::max(box->xmax, p.x());
      box->ymin = std::min(box->ymin, p.y());
      box->ymax = std::max(box->ymax, p.y());
    }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Options and presets

const char* ToString(NavGrade g) {
  switch (g) {
    case NavGrade::kCaCode:
      return "ca";
    case NavGrade::kDgps:
      return "dgps";
    case NavGrade::kRtk:
      return "rtk";
    case NavGrade::kPostProcessed:
      return "ppk";
  }
  return "?";
}

NavGrade ParseNavGrade(const std::string& s) {
  const std::string l = ToLower(s);
  if (l == "ca") return NavGrade::kCaCode;
  if (l == "dgps") return NavGrade::kDgps;
  if (l == "rtk") return NavGrade::kRtk;
  if (l == "ppk") return NavGrade::kPostProcessed;
  throw InputError("unknown GNSS/INS grade '" + s + "' (known: ca, dgps, rtk, ppk)");
}

NavErrorOptions NavErrorOptions::Preset(NavGrade grade) {
  NavErrorOptions o;
  o.grade = grade;
  switch (grade) {
    case NavGrade::kCaCode:  // 4-6 m; slowly varying (ionosphere, ephemeris); MEMS IMU
      o.sigma_horizontal_m = 3.5;
      o.sigma_vertical_m = 5.5;
      o.correlation_time_s = 300;
      o.bias_sigma_m = 2.0;
      o.sigma_roll_pitch_deg = 0.3;
      o.sigma_heading_deg = 0.8;
      break;
    case NavGrade::kDgps:  // 0.5-2 m
      o.sigma_horizontal_m = 0.7;
      o.sigma_vertical_m = 1.2;
      o.correlation_time_s = 120;
      o.bias_sigma_m = 0.5;
      o.sigma_roll_pitch_deg = 0.05;
      o.sigma_heading_deg = 0.1;
      break;
    case NavGrade::kRtk:  // 0.1-0.3 m
      o.sigma_horizontal_m = 0.1;
      o.sigma_vertical_m = 0.2;
      o.correlation_time_s = 20;
      o.bias_sigma_m = 0.1;
      o.sigma_roll_pitch_deg = 0.01;
      o.sigma_heading_deg = 0.04;
      break;
    case NavGrade::kPostProcessed:  // 0.05-0.3 m, roll/pitch 0.005 deg, heading 0.03 deg
      o.sigma_horizontal_m = 0.08;
      o.sigma_vertical_m = 0.15;
      o.correlation_time_s = 30;
      o.bias_sigma_m = 0.1;
      o.sigma_roll_pitch_deg = 0.005;
      o.sigma_heading_deg = 0.03;
      break;
  }
  return o;
}

std::vector<std::string> NavErrorOptions::Check() const {
  std::vector<std::string> p;
  for (auto [name, v] : {std::pair{"nav.sigma_horizontal_m", sigma_horizontal_m},
                         {"nav.sigma_vertical_m", sigma_vertical_m},
                         {"nav.correlation_time_s", correlation_time_s},
                         {"nav.sigma_roll_pitch_deg", sigma_roll_pitch_deg},
                         {"nav.sigma_heading_deg", sigma_heading_deg},
                         {"nav.bias_sigma_m", bias_sigma_m},
                         {"nav.drift_sigma_mps", drift_sigma_mps}})
    if (!(v >= 0 && std::isfinite(v))) p.push_back(Problem(name, v, "must be finite and >= 0"));
  if (flights < 1) p.push_back(Problem("nav.flights", flights, "must be >= 1"));
  return p;
}

std::vector<std::string> SurveyOptions::Check() const {
  std::vector<std::string> p;
  auto append = [&](const std::vector<std::string>& more) {
    p.insert(p.end(), more.begin(), more.end());
  };
  if (!(scale > 0 && scale <= 1.0)) p.push_back(Problem("scale", scale, "must be in (0, 1]"));
  if (!(std::fabs(origin_lat_deg) < 80))
    p.push_back(Problem("origin_lat_deg", origin_lat_deg, "must be within +-80"));
  if (!(std::fabs(origin_lon_deg) <= 180))
    p.push_back(Problem("origin_lon_deg", origin_lon_deg, "must be within +-180"));
  if (gcps < 0) p.push_back(Problem("gcps", gcps, "must be >= 0"));
  if (cps < 0) p.push_back(Problem("cps", cps, "must be >= 0"));
  if (!(target_size_m > 0))
    p.push_back(Problem("target_size_m", target_size_m, "must be positive"));
  if (!(click_sigma_min_px >= 0 && click_sigma_max_px >= click_sigma_min_px))
    p.push_back(
        Problem("click_sigma_max_px", click_sigma_max_px, "must be >= click_sigma_min_px >= 0"));
  if (!(user_dem_post_m >= 1))
    p.push_back(Problem("user_dem_post_m", user_dem_post_m, "must be >= 1"));
  if (!(truth_dem_cell_m > 0))
    p.push_back(Problem("truth_dem_cell_m", truth_dem_cell_m, "must be positive"));
  if (!dem_file.empty() && !dem::ParseVerticalDatum(dem_vertical))
    p.push_back("dem_vertical must be egm96 or ellipsoidal (got '" + dem_vertical + "')");
  append(sensor.Check());
  append(flight.Check());
  append(terrain.Check());
  append(scene.Check());
  append(render.Check());
  append(nav.Check());
  return p;
}

std::vector<std::string> SurveyPresetNames() {
  return {"demo", "mountain", "oblique", "block-10k"};
}

SurveyOptions SurveyPreset(const std::string& name) {
  SurveyOptions o;
  o.preset = name;
  o.mounting.lever_arm_gps_ins = {0.35, -0.12, -1.45};  // antenna above and ahead of the INS
  o.mounting.lever_arm_ins_cam = {0.05, 0.02, 0.21};    // camera just below the INS
  o.mounting.boresight_deg = {0.08, -0.06, 0.1};
  if (name == "demo") {
    // 21 images, 3 strips, flat urban block around a town centre.
    o.scale = 0.2;
    ApplyTypicalDistortion(&o.sensor);
    o.flight.strips = 3;
    o.flight.images_per_strip = 7;
    o.flight.gsd_m = 0.05;
    o.terrain.relief_m = 12.0;
    o.scene.layout.urban_radius_m = 500.0;
    o.nav = NavErrorOptions::Preset(NavGrade::kPostProcessed);
    o.gcps = 5;
    // 12 check points: fewer cannot tell a bias of a few centimetres from noise.
    o.cps = 12;
    o.target_size_m = 2.0;
    return o;
  }
  if (name == "mountain") {
    // Steep Alpine relief with forests and villages; DEM errors grow with the slope.
    o.scale = 0.15;
    o.flight.strips = 4;
    o.flight.images_per_strip = 8;
    o.flight.gsd_m = 0.1;
    o.terrain.base_height_m = 1800.0;
    o.terrain.relief_m = 550.0;
    o.terrain.wavelength_m = 3500.0;
    o.terrain.mountains = true;
    o.scene.cell_m = 1.0;
    o.scene.layout.urban_radius_m = 0.0;
    o.scene.layout.suburb_radius_m = 250.0;
    o.scene.layout.forest_fraction = 0.45;
    o.nav = NavErrorOptions::Preset(NavGrade::kRtk);
    o.gcps = 6;
    o.cps = 12;
    o.target_size_m = 3.0;
    o.truth_dem_cell_m = 4.0;
    return o;
  }
  if (name == "oblique") {
    // A sweep camera: groups of 7 narrow frames across track per exposure station.
    o.scale = 0.12;
    o.sensor = SweepFrameCamera();
    o.flight.strips = 2;
    o.flight.images_per_strip = 5;
    o.flight.sweep_frames = 7;
    o.flight.forward_overlap = 0.6;
    o.flight.side_overlap = 0.3;
    o.flight.gsd_m = 0.04;
    o.scene.cell_m = 1.0;
    o.scene.layout.urban_radius_m = 900.0;
    o.scene.layout.suburb_radius_m = 1600.0;
    // Lever arms along the roll axis: invariant under the sweep rotation (flight.h).
    o.mounting.lever_arm_gps_ins = {0.8, 0.0, 0.0};
    o.mounting.lever_arm_ins_cam = {0.15, 0.0, 0.0};
    o.nav = NavErrorOptions::Preset(NavGrade::kPostProcessed);
    o.gcps = 6;
    o.cps = 12;
    o.target_size_m = 3.0;
    o.truth_dem_cell_m = 4.0;
    return o;
  }
  if (name == "block-10k") {
    // 100 strips x 100 images, poses only: the scale benchmark of view selection.
    o.render_images = false;
    o.flight.strips = 100;
    o.flight.images_per_strip = 100;
    o.flight.gsd_m = 0.1;
    o.terrain.relief_m = 40.0;
    o.terrain.wavelength_m = 8000.0;
    o.nav = NavErrorOptions::Preset(NavGrade::kDgps);
    o.gcps = 40;
    o.cps = 60;
    o.truth_dem_cell_m = 30.0;
    return o;
  }
  std::string known;
  for (const auto& n : SurveyPresetNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown synth preset '" + name + "' (known: " + known + ")");
}

// ---------------------------------------------------------------------------------------------

namespace {

struct ControlSite {
  std::string id;
  bool gcp = true;
  Eigen::Vector3d true_enu = Eigen::Vector3d::Zero();
};

// GCPs around the block border and centre, CPs inside, all jittered.
std::vector<ControlSite> PlaceControl(const SurveyOptions& o, const Box2& region, uint64_t seed) {
  static const double kGcp[][2] = {{0.05, 0.05}, {0.95, 0.95}, {0.95, 0.05},
                                   {0.05, 0.95}, {0.5, 0.5},   {0.5, 0.05},
                                   {0.5, 0.95},  {0.05, 0.5},  {0.95, 0.5}};
  static const double kCp[][2] = {{0.27, 0.27}, {0.73, 0.73}, {0.73, 0.27}, {0.27, 0.73},
                                  {0.5, 0.27},  {0.5, 0.73},  {0.27, 0.5},  {0.73, 0.5},
                                  {0.38, 0.62}, {0.62, 0.38}, {0.38, 0.38}, {0.62, 0.62},
                                  {0.17, 0.38}, {0.83, 0.62}, {0.38, 0.83}, {0.62, 0.17}};
  Rng rng(seed, 0xc0);
  std::vector<ControlSite> sites;
  auto add = [&](bool gcp, int index, double fx, double fy) {
    ControlSite s;
    s.gcp = gcp;
    char buf[32];
    std::snprintf(buf, sizeof buf, gcp ? "GCP%02d" : "CP%02d", index + 1);
    s.id = buf;
    fx = std::clamp(fx + rng.Uniform(-0.03, 0.03), 0.0, 1.0);
    fy = std::clamp(fy + rng.Uniform(-0.03, 0.03), 0.0, 1.0);
    s.true_enu = {region.xmin + fx * region.width(), region.ymin + fy * region.height(), 0.0};
    sites.push_back(s);
  };
  for (int i = 0; i < o.gcps; ++i) {
    if (i < 9)
      add(true, i, kGcp[i][0], kGcp[i][1]);
    else {
      const double v = rng.Uniform();
      add(true, i, rng.Uniform(), v);
    }
  }
  for (int i = 0; i < o.cps; ++i) {
    if (i < 16)
      add(false, i, kCp[i][0], kCp[i][1]);
    else {
      const double v = rng.Uniform(0.1, 0.9);
      add(false, i, rng.Uniform(0.1, 0.9), v);
    }
  }
  return sites;
}

// The SRTM-like "user DEM": 3 arc-second geographic posts (about 90 m), heights of the bare
// terrain averaged over the post, a constant bias, a correlated error field, a slope-dependent
// error and EGM96 orthometric heights - the errors real SRTM data shows. No buildings.
GeoRaster MakeUserDem(const SurveyOptions& o, const geo::Georeference& georef, const Box2& enu_box,
                      const HeightFunction& terrain, uint64_t seed) {
  const geo::LocalFrame& frame = georef.frame();
  double lat_min = 90, lat_max = -90, lon_min = 180, lon_max = -180;
  const double margin = 1500.0;
  for (double x : {enu_box.xmin - margin, enu_box.xmax + margin})
    for (double y : {enu_box.ymin - margin, enu_box.ymax + margin}) {
      const geo::Geodetic g = frame.FromEnu({x, y, 0.0});
      lat_min = std::min(lat_min, g.lat_deg);
      lat_max = std::max(lat_max, g.lat_deg);
      lon_min = std::min(lon_min, g.lon_deg);
      lon_max = std::max(lon_max, g.lon_deg);
    }
  GeoRaster r;
  r.crs = "EPSG:4326";
  const double step_deg = o.user_dem_post_m / 90.0 * (3.0 / 3600.0);
  r.dx = r.dy = step_deg;
  r.x0 = std::floor(lon_min / step_deg) * step_deg - 0.5 * step_deg;
  r.y0 = std::ceil(lat_max / step_deg) * step_deg + 0.5 * step_deg;
  r.cols = static_cast<int>(std::ceil((lon_max - r.x0) / step_deg)) + 1;
  r.rows = static_cast<int>(std::ceil((r.y0 - lat_min) / step_deg)) + 1;
  r.values.resize(size_t(r.cols) * r.rows);
  Rng rng(seed, 0xde3);
  const double bias = rng.Normal(o.user_dem_bias_m);
  const uint64_t field = rng.Next();
  const double post = o.user_dem_post_m;
  for (int row = 0; row < r.rows; ++row)
    for (int col = 0; col < r.cols; ++col) {
      const double lon = r.x0 + (col + 0.5) * r.dx, lat = r.y0 - (row + 0.5) * r.dy;
      const Eigen::Vector3d c = frame.ToEnu({lat, lon, 0.0});
      // Mean of the terrain over the post (5 x 5 samples) and its slope.
      double sum = 0;
      for (int j = -2; j <= 2; ++j)
        for (int i = -2; i <= 2; ++i) sum += terrain(c.x() + i * post / 5, c.y() + j * post / 5);
      const double z = sum / 25;
      const double sx =
          (terrain(c.x() + post / 2, c.y()) - terrain(c.x() - post / 2, c.y())) / post;
      const double sy =
          (terrain(c.x(), c.y() + post / 2) - terrain(c.x(), c.y() - post / 2)) / post;
      const double slope = std::hypot(sx, sy);
      const double corr =
          o.user_dem_sigma_m * Fbm(field, c.x(), c.y(), o.user_dem_corr_length_m, 3, 0.5f) * 1.8;
      const double white =
          ToNormal(Hash(field, static_cast<uint64_t>(row), static_cast<uint64_t>(col)));
      const double err = bias + corr + (1.0 + o.user_dem_slope_factor * slope) * white;
      // ENU z -> ellipsoidal height at the post: the ENU point (c.x, c.y, z) on the ellipsoid.
      const geo::Geodetic g = frame.FromEnu({c.x(), c.y(), z});
      const double h = g.h + err;
      r.values[size_t(row) * r.cols + col] =
          static_cast<float>(std::round((h - geo::Egm96Undulation(lat, lon)) * 1.0));  // SRTM: 1 m
    }
  return r;
}

}  // namespace

SurveyReport GenerateSurvey(const SurveyOptions& o, const std::filesystem::path& out_dir,
                            Progress& progress) {
  const auto t_start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  if (const auto p = o.Check(); !p.empty()) throw InputError("synth options: " + p.front());
  SurveyReport report;
  std::error_code ec;
  std::filesystem::create_directories(out_dir / "images", ec);
  std::filesystem::create_directories(out_dir / "dem", ec);
  std::filesystem::create_directories(out_dir / "truth", ec);
  if (ec)
    throw InputError(Location{out_dir.string(), 0, ""},
                     "cannot create the output folder: " + ec.message());

  // Location and frame.
  geo::Geodetic origin{o.origin_lat_deg, o.origin_lon_deg, 0.0};
  std::string crs = o.crs;
  if (!o.dem_file.empty()) {
    origin = DemCentre(o.dem_file);
    crs = geo::UtmEpsgFor(origin.lat_deg, origin.lon_deg);
  }
  const geo::Georeference georef(crs, origin);
  const Intrinsics k = o.sensor.Scaled(o.scale);
  const Eigen::Vector2d centre(0.0, 0.0);

  // Plan at z = 0 first: the horizontal layout does not depend on the terrain height.
  FlightPlan plan = PlanFlight(o.flight, o.sensor, o.mounting, georef, centre, 0.0, o.seed);
  Box2 rough{1e300, 1e300, -1e300, -1e300};
  for (const Exposure& e : plan.exposures)
    ExtendByFootprint(k, e.pose, -plan.flying_height_m * 1.3, 5 * plan.flying_height_m, &rough);

  // Terrain: procedural or the user's DEM.
  HeightFunction terrain;
  std::shared_ptr<dem::DemGrid> dem_grid;
  if (!o.dem_file.empty()) {
    dem::DemLoadOptions lo;
    lo.margin_m = 300.0;
    lo.spacing_m = std::max(o.scene.cell_m * 4, 2.0);
    auto sub = progress.Sub(0.0, 0.05, "loading DEM: ");
    dem_grid = std::make_shared<dem::DemGrid>(
        dem::LoadDem(o.dem_file, *dem::ParseVerticalDatum(o.dem_vertical), georef.frame(),
                     dem::EnuBox(Eigen::Vector2d(rough.xmin, rough.ymin),
                                 Eigen::Vector2d(rough.xmax, rough.ymax)),
                     lo, *sub));
    terrain = [dem_grid](double x, double y) {
      const dem::EnuBox e = dem_grid->extent();
      return *dem_grid->HeightAt(std::clamp(x, e.min().x(), e.max().x()),
                                 std::clamp(y, e.min().y(), e.max().y()));
    };
  } else {
    terrain = ProceduralTerrain(o.terrain, o.seed);
  }

  // Mean and minimum terrain height under the block, then the real plan.
  double zsum = 0, zmin = 1e300;
  int zn = 0;
  for (int j = 0; j <= 40; ++j)
    for (int i = 0; i <= 40; ++i) {
      const double z =
          terrain(rough.xmin + i * rough.width() / 40, rough.ymin + j * rough.height() / 40);
      zsum += z;
      zmin = std::min(zmin, z);
      ++zn;
    }
  const double mean_z = zsum / zn;
  plan = PlanFlight(o.flight, o.sensor, o.mounting, georef, centre, mean_z, o.seed);
  report.images = static_cast<int>(plan.exposures.size());
  report.flying_height_m = plan.flying_height_m;
  report.gsd_m = o.flight.gsd_m / o.scale;
  Box2 cover{1e300, 1e300, -1e300, -1e300};
  for (const Exposure& e : plan.exposures)
    ExtendByFootprint(k, e.pose, zmin - 20.0, 5 * plan.flying_height_m, &cover);
  cover.xmin -= 40;
  cover.ymin -= 40;
  cover.xmax += 40;
  cover.ymax += 40;

  // Control points inside the area covered by the exposure centres.
  Box2 centres{1e300, 1e300, -1e300, -1e300};
  for (const Exposure& e : plan.exposures) {
    centres.xmin = std::min(centres.xmin, e.pose.C.x());
    centres.xmax = std::max(centres.xmax, e.pose.C.x());
    centres.ymin = std::min(centres.ymin, e.pose.C.y());
    centres.ymax = std::max(centres.ymax, e.pose.C.y());
  }
  const double pad = 0.15 * std::min(k.width, k.height) * report.gsd_m;
  if (centres.width() < 2 * pad) centres.xmin -= pad, centres.xmax += pad;
  if (centres.height() < 2 * pad) centres.ymin -= pad, centres.ymax += pad;
  std::vector<ControlSite> sites = PlaceControl(o, centres, o.seed);
  std::vector<Eigen::Vector2d> clear;
  for (const auto& s : sites) clear.push_back(s.true_enu.head<2>());

  // Scene and rendering.
  std::unique_ptr<Scene> scene;
  const auto t_scene = Clock::now();
  if (o.render_images) {
    auto sub = progress.Sub(0.05, 0.12, "scene: ");
    scene = std::make_unique<Scene>(terrain, o.scene, o.seed, cover, centre, clear, *sub);
    report.buildings = scene->buildings().size();
    report.trees = scene->trees().size();
  }
  for (auto& s : sites)
    s.true_enu.z() = scene ? scene->Ground(s.true_enu.x(), s.true_enu.y())
                           : terrain(s.true_enu.x(), s.true_enu.y());
  report.seconds_scene = Since(t_scene);

  const auto t_render = Clock::now();
  if (scene) {
    std::vector<Target> targets;
    for (const auto& s : sites) targets.push_back({s.id, s.true_enu, o.target_size_m});
    const Texturer texturer(*scene, targets, o.seed);
    for (size_t i = 0; i < plan.exposures.size(); ++i) {
      const Exposure& e = plan.exposures[i];
      const double f0 = 0.12 + 0.78 * i / plan.exposures.size();
      const double f1 = 0.12 + 0.78 * (i + 1) / plan.exposures.size();
      auto sub = progress.Sub(f0, f1, "image " + e.name + ": ");
      const RgbImage img =
          RenderImage(*scene, texturer, k, e.pose, o.render, Hash(o.seed, 0x1a6e, i), *sub);
      AtomicFileReplacement file(out_dir / "images" / (e.name + ".tif"), ".tif");
      WriteTiff(img, file.temp_path());
      file.Commit();
      ++report.rendered;
    }
  }
  report.seconds_render = Since(t_render);
  progress.Report(0.9, "measurements");

  // ---- Measurements -----------------------------------------------------------------------
  Project project;
  project.crs = crs;
  project.origin = origin;
  Sensor sensor;
  sensor.id = o.sensor.id;
  sensor.intrinsics = k;
  project.sensors.push_back(sensor);
  project.mounting = o.mounting;
  project.mounting.boresight_deg.setZero();  // unknown to the operator: to be estimated

  Rng nav_rng(o.seed, 0x9a5);
  GpsErrorModel gps_truth;
  gps_truth.bias = NormalVector3(nav_rng, Eigen::Vector3d::Constant(o.nav.bias_sigma_m));
  gps_truth.drift = NormalVector3(nav_rng, Eigen::Vector3d::Constant(o.nav.drift_sigma_mps));
  gps_truth.t0 = o.flight.start_time_s;
  // Per strip: the flight it belongs to and its error model (the first flight's bias and the
  // survey's drift come from nav_rng as before, so surveys with one flight and one drift keep
  // their measurements; the other flights' biases and the strips' drifts from their own stream).
  int strips = 0;
  for (const Exposure& e : plan.exposures) strips = std::max(strips, e.strip + 1);
  const int flights = std::min(o.nav.flights, std::max(strips, 1));
  std::vector<Eigen::Vector3d> flight_bias(flights, gps_truth.bias);
  std::vector<int> strip_flight(strips, 0);
  std::vector<GpsErrorModel> strip_gps(strips, gps_truth);
  std::vector<std::string> strip_group(strips);
  {
    Rng extra(o.seed, 0x9a6);
    auto draw = [&](double sigma) {
      const double x = extra.Normal(sigma), y = extra.Normal(sigma);
      return Eigen::Vector3d(x, y, extra.Normal(sigma));
    };
    for (int f = 1; f < flights; ++f) flight_bias[f] = draw(o.nav.bias_sigma_m);
    std::vector<char> seen(strips, 0);
    for (const Exposure& e : plan.exposures) {
      if (seen[e.strip]) continue;
      seen[e.strip] = 1;
      GpsErrorModel& g = strip_gps[e.strip];
      strip_flight[e.strip] = e.strip * flights / strips;
      strip_group[e.strip] = e.group;
      g.bias = flight_bias[strip_flight[e.strip]];
      if (o.nav.drift_per_strip) {
        g.drift = draw(o.nav.drift_sigma_mps);
        g.t0 = e.time;  // exposures are in flight order: the strip's first
      }
    }
  }
  Eigen::Vector3d gm = Eigen::Vector3d::Zero();  // Gauss-Markov state (unit variance)
  double t_prev = 0;
  bool first = true;
  const Eigen::Vector3d sig(o.nav.sigma_horizontal_m, o.nav.sigma_horizontal_m,
                            o.nav.sigma_vertical_m);
  // A sweep camera's frames are under a second apart and come from one GNSS/INS solution,
  // whose error does not change in that time: the frames of one sweep share the position error
  // and the body attitude error (what the camera-group term relies on).
  const bool sweeps = o.flight.sweep_frames > 0;
  std::string sweep_group;
  RollPitchHeading attitude_error;
  truth_file::TruthFile truth;  // truth.json
  for (const Exposure& e : plan.exposures) {
    const bool same_sweep = sweeps && !first && e.group == sweep_group;
    sweep_group = e.group;
    // Correlated position error, advanced in time order (exposures are in flight order).
    if (!same_sweep) {
      const double phi = first || o.nav.correlation_time_s <= 0
                             ? 0.0
                             : std::exp(-(e.time - t_prev) / o.nav.correlation_time_s);
      for (int a = 0; a < 3; ++a) gm[a] = phi * gm[a] + std::sqrt(1 - phi * phi) * nav_rng.Normal();
      attitude_error.roll_deg = nav_rng.Normal(o.nav.sigma_roll_pitch_deg);
      attitude_error.pitch_deg = nav_rng.Normal(o.nav.sigma_roll_pitch_deg);
      attitude_error.heading_deg = nav_rng.Normal(o.nav.sigma_heading_deg);
      t_prev = e.time;
    }
    first = false;
    const GpsErrorModel& gps_error = strip_gps[e.strip];
    const Eigen::Vector3d antenna_true =
        PredictNavMeasurement(e.pose, o.mounting, gps_error, e.time, Eigen::Matrix3d::Identity())
            .antenna;
    const Eigen::Vector3d antenna = antenna_true + sig.cwiseProduct(gm);
    // INS attitude against NED at the (measured) antenna, as MeasuredPose evaluates it.
    const NavMeasurement m = PredictNavMeasurement(e.pose, o.mounting, gps_error, e.time,
                                                   georef.R_enu_from_local_ned(antenna));
    // The error acts on the body attitude; a sweep frame's virtual INS frame is the body
    // rotated by the sweep angle about body x, and carries the body's error.
    // (flight.cc: R_world_from_ins = R_world_from_body * Rx(-sweep)).
    const Eigen::Matrix3d R_body_from_virtual =
        Eigen::AngleAxisd(-e.sweep_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
    RollPitchHeading rph = RollPitchHeadingFrom(
        e.sweep_deg == 0 ? m.R_ned_from_body
                         : Eigen::Matrix3d(m.R_ned_from_body * R_body_from_virtual.transpose()));
    rph.roll_deg += attitude_error.roll_deg;
    rph.pitch_deg += attitude_error.pitch_deg;
    rph.heading_deg = std::remainder(rph.heading_deg + attitude_error.heading_deg, 360.0);
    if (e.sweep_deg != 0) rph = RollPitchHeadingFrom(R_ned_from_body(rph) * R_body_from_virtual);

    Image img;
    img.name = e.name;
    img.path = "images/" + e.name + ".tif";
    img.sensor = sensor.id;
    img.group = e.group;
    img.time = e.time;
    GpsFix fix;
    fix.xyz = georef.EnuToMap(antenna);
    fix.sigma = sig;
    img.gps = fix;
    AttitudeFix att;
    att.rph = rph;
    att.sigma_deg = Eigen::Vector3d(o.nav.sigma_roll_pitch_deg, o.nav.sigma_roll_pitch_deg,
                                    o.nav.sigma_heading_deg);
    img.attitude = att;
    project.images.push_back(img);

    const Eigen::Vector3d c_map = georef.EnuToMap(e.pose.C);
    const OmegaPhiKappa opk =
        OpkFromCameraRotation(e.pose.R_cam_from_world, georef.R_enu_from_grid(c_map));
    const RollPitchHeading rph_true = RollPitchHeadingFrom(m.R_ned_from_body);
    truth.cameras.push_back({e.name, c_map, opk.omega_deg, opk.phi_deg, opk.kappa_deg, e.time,
                             e.group, e.strip, strip_flight[e.strip], e.sweep_deg,
                             georef.EnuToMap(antenna_true), rph_true.roll_deg, rph_true.pitch_deg,
                             rph_true.heading_deg});
  }

  // Control points: surveyed coordinates and manual image measurements.
  Rng cp_rng(o.seed, 0xc11c);
  std::vector<double> click_sigma(plan.exposures.size());
  for (auto& s : click_sigma) s = cp_rng.Uniform(o.click_sigma_min_px, o.click_sigma_max_px);
  const double margin_px = 0.5 * o.target_size_m / report.gsd_m + 2.0;
  for (const ControlSite& s : sites) {
    ControlPoint cp;
    cp.id = s.id;
    cp.type = s.gcp ? PointType::kGcp : PointType::kCp;
    cp.sigma = Eigen::Vector3d(o.survey_sigma_h_m, o.survey_sigma_h_m, o.survey_sigma_v_m);
    const Eigen::Vector3d err = NormalVector3(
        cp_rng, Eigen::Vector3d(o.survey_sigma_h_m, o.survey_sigma_h_m, o.survey_sigma_v_m));
    cp.xyz = georef.EnuToMap(s.true_enu + err);
    std::vector<truth_file::Observation> true_obs;
    for (size_t i = 0; i < plan.exposures.size(); ++i) {
      const Exposure& e = plan.exposures[i];
      const auto px = ProjectPoint(k, e.pose, s.true_enu);
      if (!px || !k.Contains(*px, margin_px)) continue;
      if (scene) {
        const Eigen::Vector3d d = (s.true_enu - e.pose.C).normalized();
        Hit hit;
        if (!scene->Intersect(e.pose.C, d, &hit) || hit.t < (s.true_enu - e.pose.C).norm() - 0.3)
          continue;
      }
      Observation ob;
      ob.image = e.name;
      const double ny = cp_rng.Normal();  // drawn first (see NormalVector3)
      ob.px = *px + click_sigma[i] * Eigen::Vector2d(cp_rng.Normal(), ny);
      ob.sigma_px = click_sigma[i];
      cp.observations.push_back(ob);
      true_obs.push_back({e.name, *px});
      ++report.observations;
    }
    // A check point seen in fewer than two images cannot be intersected, a GCP in none is
    // unused: an operator would not have surveyed them.
    if (cp.observations.size() < (s.gcp ? 1u : 2u)) {
      LogWarning("synth: " + s.id + " is visible in " + std::to_string(cp.observations.size()) +
                 " images only; left out");
      report.observations -= static_cast<int>(cp.observations.size());
      continue;
    }
    project.control_points.push_back(cp);
    const Eigen::Vector3d t_map = georef.EnuToMap(s.true_enu);
    truth.points.push_back({s.id, s.gcp ? "gcp" : "cp", t_map, std::move(true_obs)});
  }

  // ---- DEMs ---------------------------------------------------------------------------------
  progress.Report(0.92, "writing DEMs");
  WriteGeoTiff(MakeUserDem(o, georef, cover, terrain, o.seed), out_dir / "dem" / "srtm90.tif");
  DemRef dem_ref;
  dem_ref.path = "dem/srtm90.tif";
  dem_ref.vertical = DemRef::Vertical::kEgm96;
  project.dem = dem_ref;
  {
    double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
    for (double x : {cover.xmin, cover.xmax})
      for (double y : {cover.ymin, cover.ymax}) {
        const Eigen::Vector3d m = georef.EnuToMap({x, y, mean_z});
        xmin = std::min(xmin, m.x());
        xmax = std::max(xmax, m.x());
        ymin = std::min(ymin, m.y());
        ymax = std::max(ymax, m.y());
      }
    const HeightFunction dtm =
        scene ? HeightFunction([&](double x, double y) { return scene->Ground(x, y); }) : terrain;
    auto sub = progress.Sub(0.92, 0.96, "true DTM: ");
    WriteGeoTiff(
        SampleSurfaceInMapCrs(georef, xmin, ymin, xmax, ymax, o.truth_dem_cell_m, dtm, *sub),
        out_dir / "truth" / "dtm.tif");
    if (scene) {
      auto sub2 = progress.Sub(0.96, 0.99, "true DSM: ");
      const HeightFunction dsm = [&](double x, double y) {
        return scene->SurfaceWithBuildings(x, y);
      };
      WriteGeoTiff(SampleSurfaceInMapCrs(georef, xmin, ymin, xmax, ymax, 0.5 * o.truth_dem_cell_m,
                                         dsm, *sub2),
                   out_dir / "truth" / "dsm.tif");
    }
  }
  const Eigen::Vector3d ground_map = georef.EnuToMap({0.0, 0.0, mean_z});
  project.ground_plane_height = ground_map.z();
  project.truth = "truth.json";

  // ---- Files --------------------------------------------------------------------------------
  truth.format = "aerotri-truth";
  truth.version = 1;
  truth.preset = o.preset;
  truth.seed = o.seed;
  truth.scale = o.scale;
  truth.crs = crs;
  truth.gsd_m = report.gsd_m;
  truth.flying_height_m = plan.flying_height_m;
  truth.mounting = truth_file::Mounting{o.mounting.lever_arm_gps_ins, o.mounting.lever_arm_ins_cam,
                                        o.mounting.boresight_deg, std::nullopt};
  truth.gps_bias_m = gps_truth.bias;
  truth.gps_drift_mps = gps_truth.drift;
  truth.gps_t0 = gps_truth.t0;
  for (int f = 0; f < flights; ++f) {
    truth_file::Flight fl{f, {}, flight_bias[f]};
    for (int s = 0; s < strips; ++s)
      if (strip_flight[s] == f) fl.strips.push_back(s);
    truth.gps_flights.push_back(fl);
  }
  for (int s = 0; s < strips; ++s)
    truth.gps_strips.push_back(
        {s, strip_group[s], strip_flight[s], strip_gps[s].t0, strip_gps[s].drift});
  truth.gps_error_frame = "enu";
  truth.nav_grade = ToString(o.nav.grade);
  truth.dem = truth_file::Raster{"truth/dtm.tif", "ellipsoidal", "bare earth"};
  if (scene) truth.dsm = truth_file::Raster{"truth/dsm.tif", "ellipsoidal", std::nullopt};
  truth.sensor = truth_file::Sensor{sensor.id, k.f, k.cx, k.cy, k.k1, k.k2, k.k3, k.p1, k.p2};
  truth_file::WriteTruthFile(truth, out_dir / "truth.json");
  project.file = out_dir / "project.json";
  SaveProject(project, out_dir / "project.json");
  report.seconds_total = Since(t_start);
  report.cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  progress.Report(1.0, "done");
  return report;
}

}  // namespace aerotri::synth
