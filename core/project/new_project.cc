#include "core/project/new_project.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "core/geo/crs.h"
#include "core/project/derive_attitude.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri {

namespace fs = std::filesystem;

std::vector<std::string> NewProjectOptions::Check() const {
  std::vector<std::string> p;
  if (project_file.empty()) p.push_back("the project file is required");
  if (images_dir.empty()) p.push_back("--images DIR is required");
  if (poses_csv && poses_crs.empty()) p.push_back("--poses needs --poses-crs CRS");
  if (!poses_csv && !poses_crs.empty()) p.push_back("--poses-crs without --poses");
  if (f_px && (f_mm || pixel_um))
    p.push_back("--sensor: give f_px or f_mm with pixel_um, not both");
  if (f_px && !(*f_px > 0)) p.push_back("--sensor: f_px must be positive");
  if (f_mm.has_value() != pixel_um.has_value())
    p.push_back("--sensor: f_mm and pixel_um go together");
  if (f_mm && !(*f_mm > 0)) p.push_back("--sensor: f_mm must be positive");
  if (pixel_um && !(*pixel_um > 0)) p.push_back("--sensor: pixel_um must be positive");
  if (dem && !dem_vertical)
    p.push_back("--dem needs --dem-vertical egm96|ellipsoidal (heights are never guessed)");
  if (!dem && dem_vertical) p.push_back("--dem-vertical without --dem");
  for (int i = 0; i < 3; ++i)
    if (!(exif_sigma_m[i] > 0)) p.push_back("exif_sigma_m must be positive");
  if (ground_plane_height && !std::isfinite(*ground_plane_height))
    p.push_back("--ground-height must be a finite number");
  return p;
}

namespace {

std::string RelativeTo(const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(fs::absolute(file), ec);
  const fs::path d = fs::weakly_canonical(fs::absolute(dir), ec);
  const fs::path rel = a.lexically_relative(d);
  return rel.empty() ? a.string() : rel.generic_string();
}

// The sensor of images of this size: --sensor's focal length, else the EXIF one (a nominal value
// with the lens distortion unknown: calibration "exif").
Sensor SensorFor(const NewProjectOptions& o, const std::string& id, const ImageSize& size,
                 const fs::path& sample) {
  if (o.f_px) return Sensor{id, Intrinsics::Ideal(size.width, size.height, *o.f_px), ""};
  if (o.f_mm)
    return Sensor{id, Intrinsics::FromMillimetres(size.width, size.height, *o.f_mm, *o.pixel_um),
                  ""};
  const ExifFocal f = ReadExifFocal(sample);
  if (const auto focal = FocalLengthFromExif(f, size)) {
    char f_px[32];
    std::snprintf(f_px, sizeof f_px, "%.1f", focal->f_px);
    const std::string line = sample.string() + ": focal length " + f_px + " px from " + focal->rule;
    // Only the focal-plane resolution is a measurement; the others are nominal values.
    if (f.f_px)
      LogInfo(line);
    else
      LogWarning(line + "; give --sensor for accuracy");
    return Sensor{id, Intrinsics::Ideal(size.width, size.height, focal->f_px), "exif"};
  }
  throw InputError(Location{sample.string(), 0, "sensor"},
                   "no focal length in EXIF; give --sensor f_mm=F,pixel_um=P or --sensor f_px=F");
}

}  // namespace

Project CreateProject(const NewProjectOptions& o, Progress& progress) {
  if (const auto problems = o.Check(); !problems.empty()) {
    std::string m = "aerotri-cli new: ";
    for (size_t i = 0; i < problems.size(); ++i) m += (i ? "; " : "") + problems[i];
    throw InputError(m);
  }
  // The project file's folder may not exist yet (`new sub/project.json`), and a path relative to
  // it ("../images/a.tif") cannot be opened through a missing folder. So the importers see the
  // image paths as listed (p.file stays empty until the end) and the paths are made relative
  // to the project's folder last.
  Project p;
  const fs::path project_dir =
      o.project_file.parent_path().empty() ? fs::path(".") : o.project_file.parent_path();

  // ---- images and sensors
  const std::vector<fs::path> files = ListImageFiles(o.images_dir);
  if (files.empty())
    throw InputError(Location{o.images_dir.string(), 0, ""},
                     "no images (tif, tiff, jpg, jpeg, png) in this folder");
  std::map<std::pair<int, int>, std::string> sensor_of_size;
  for (size_t i = 0; i < files.size(); ++i) {
    progress.ThrowIfCancelled();
    progress.Report(0.5 * i / files.size(), "reading image headers");
    const ImageSize size = ReadImageSize(files[i]);
    auto [it, inserted] = sensor_of_size.emplace(std::pair{size.width, size.height}, "");
    if (inserted) {
      it->second = "cam" + std::to_string(p.sensors.size());
      p.sensors.push_back(SensorFor(o, it->second, size, files[i]));
    }
    Image im;
    im.name = files[i].filename().string();
    im.path = files[i].string();
    im.sensor = it->second;
    p.images.push_back(std::move(im));
  }

  // ---- poses and the project CRS
  if (o.poses_csv) {
    PoseCsvOptions po;
    po.crs = o.poses_crs;
    po.attitude = o.attitude;
    PoseTable table = ReadPoseCsv(*o.poses_csv, po);
    if (o.crs.empty()) {
      std::vector<Eigen::Vector3d> pts;
      for (const auto& r : table.rows) pts.push_back(r.gps.xyz);
      p.crs = BlockUtmCrs(pts, table.crs);
    } else {
      p.crs = geo::DescribeCrs(geo::ExpandCrsShorthand(o.crs)).definition;
    }
    TransformPoses(table, p.crs);
    // Sensors come from the image sizes (cam0, ...). A camera column that names none of them is
    // another program's camera description (ODM: "dji fc6310r 5472 3648 brown 0.6666"), not a
    // sensor id: it is ignored, with a warning, rather than leaving images on a missing sensor.
    std::set<std::string> ignored;
    for (PoseRecord& r : table.rows) {
      if (r.sensor.empty() || p.FindSensor(r.sensor)) continue;
      if (ignored.insert(r.sensor).second)
        LogWarning(table.file + ":" + std::to_string(r.line) + ": camera '" + r.sensor +
                   "' is not a sensor of the new project (sensors come from the image sizes); "
                   "ignored");
      r.sensor.clear();
    }
    const int n = ApplyPoses(table, p);
    LogInfo(o.poses_csv->string() + ": poses for " + std::to_string(n) + " of " +
            std::to_string(p.images.size()) + " images");
  } else {
    if (o.crs.empty()) {
      std::vector<Eigen::Vector3d> pts;
      for (const auto& f : files)
        if (auto g = ReadExifGps(f)) pts.emplace_back(g->lon_deg, g->lat_deg, 0.0);
      if (pts.empty())
        throw InputError(Location{o.images_dir.string(), 0, ""},
                         "no poses: give --poses CSV --poses-crs CRS, images with EXIF GPS, "
                         "or the project CRS");
      p.crs = BlockUtmCrs(pts, "EPSG:4326");
    } else {
      p.crs = geo::DescribeCrs(geo::ExpandCrsShorthand(o.crs)).definition;
    }
    auto sub = progress.Sub(0.5, 0.9, "EXIF");
    ImportExifGps(p, o.exif_sigma_m, *sub);
  }

  // ---- attitude priors for images with GPS and no attitude (XMP, then strip heading)
  if (o.derive_attitude) {
    auto sub = progress.Sub(0.9, 0.95, "attitude priors: ");
    DeriveMissingAttitudes(p, o.attitude_priors, *sub);
  }

  // ---- control points
  if (o.control_file) {
    ControlImportOptions co;
    co.crs = o.control_crs;
    for (auto& cp : ReadControlFile(*o.control_file, p, co)) p.control_points.push_back(cp);
  }

  // ---- DEM
  if (o.dem) {
    if (!fs::exists(*o.dem))
      throw InputError(Location{o.dem->string(), 0, ""}, "DEM file not found");
    ReadImageSize(*o.dem);  // GDAL must be able to open it
    p.dem = DemRef{RelativeTo(*o.dem, project_dir), *o.dem_vertical};
  }
  p.ground_plane_height = o.ground_plane_height;
  p.file = o.project_file;
  for (Image& im : p.images) im.path = RelativeTo(im.path, project_dir);
  progress.Report(1.0, "project created");
  return p;
}

Project WithAbsolutePaths(const Project& project) {
  Project p = project;
  const fs::path dir = fs::absolute(project.dir());
  auto absolute = [&dir](const std::string& path) {
    return (dir / fs::path(path)).lexically_normal().string();
  };
  for (Image& im : p.images) im.path = absolute(im.path);
  if (p.dem) p.dem->path = absolute(p.dem->path);
  return p;
}

}  // namespace aerotri
