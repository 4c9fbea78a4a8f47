// Control points: CSV (id, type, x y z, sigma) and OpenDroneMap gcp_list.txt.

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "core/geo/crs.h"
#include "core/project/csv_table.h"
#include "core/project/importers.h"
#include "core/project/map_transform.h"
#include "core/util/error.h"
#include "core/util/strings.h"

namespace aerotri {

namespace fs = std::filesystem;
using internal::CsvRow;
using internal::CsvTable;

std::vector<std::string> ControlImportOptions::Check() const {
  std::vector<std::string> problems;
  for (int i = 0; i < 3; ++i)
    if (!(default_sigma[i] > 0)) problems.push_back("default_sigma: must be positive (metres)");
  if (!(odm_sigma_px > 0)) problems.push_back("odm_sigma_px: must be positive (pixels)");
  return problems;
}

namespace {

void ThrowIfBad(const ControlImportOptions& options, const fs::path& file) {
  const auto problems = options.Check();
  if (problems.empty()) return;
  std::string m;
  for (const auto& p : problems) m += (m.empty() ? "" : "; ") + p;
  throw InputError(Location{file.string(), 0, ""}, "bad import options: " + m);
}

// A transform from the file's CRS to the project's, with the file named in its errors.
internal::MapTransform MakeTransform(const std::string& from, const Project& project,
                                     const Location& where) {
  if (project.crs.empty()) throw InputError(where, "the project has no CRS yet");
  return internal::MapTransform(from, project.crs, where);
}

}  // namespace

std::vector<ControlPoint> ReadControlCsv(const fs::path& file, const Project& project,
                                         const ControlImportOptions& options) {
  ThrowIfBad(options, file);
  const std::string crs = options.crs.empty() ? project.crs : options.crs;
  const internal::MapTransform transform =
      MakeTransform(crs, project, Location{file.string(), 0, "CRS '" + crs + "'"});
  const CsvTable t = CsvTable::Read(file);
  const int c_id = t.Require("the point id", {"id", "name", "label", "point", "point_id"});
  const int c_type = t.Require("the type (gcp | cp)", {"type", "kind", "class"});
  const int c_x = t.Require("x", {"x", "easting", "east", "e", "lon", "longitude"});
  const int c_y = t.Require("y", {"y", "northing", "north", "n", "lat", "latitude"});
  const int c_z = t.Require("z", {"z", "h", "height", "alt", "altitude", "elevation"});
  const auto c_sigma = t.Find({"sigma", "sigma_m", "sigma_xyz"});
  const auto c_sxy = t.Find({"sigma_xy", "sigma_horizontal"});
  const auto c_sx = t.Find({"sigma_x", "sigma_e"}), c_sy = t.Find({"sigma_y", "sigma_n"});
  const auto c_sz = t.Find({"sigma_z", "sigma_v", "sigma_up", "sigma_height"});

  std::map<std::string, int> seen;
  for (const auto& cp : project.control_points) seen.emplace(cp.id, 0);
  std::vector<ControlPoint> out;
  for (const CsvRow& row : t.rows()) {
    ControlPoint cp;
    cp.id = t.Text(row, c_id);
    if (auto [it, inserted] = seen.emplace(cp.id, row.line); !inserted)
      throw InputError(t.Where(row, c_id),
                       "duplicate point id '" + cp.id + "'" +
                           (it->second > 0 ? " (also line " + std::to_string(it->second) + ")"
                                           : " (already in the project)"));
    const std::string type = ToLower(t.Text(row, c_type));
    if (type == "gcp" || type == "control")
      cp.type = PointType::kGcp;
    else if (type == "cp" || type == "check")
      cp.type = PointType::kCp;
    else
      throw InputError(t.Where(row, c_type), "'" + type + "' is not gcp or cp");
    const Eigen::Vector3d p(t.Number(row, c_x), t.Number(row, c_y), t.Number(row, c_z));
    Location where = t.Where(row, -1);
    where.item = "point '" + cp.id + "'";
    cp.xyz = transform.Apply(p, where);
    cp.sigma = options.default_sigma;
    auto sigma = [&](const std::optional<int>& c, std::initializer_list<int> axes) {
      if (!c) return;
      if (auto v = t.OptionalNumber(row, *c)) {
        if (!(*v > 0)) throw InputError(t.Where(row, *c), "a sigma must be positive");
        for (int a : axes) cp.sigma[a] = *v;
      }
    };
    sigma(c_sigma, {0, 1, 2});
    sigma(c_sxy, {0, 1});
    sigma(c_sx, {0});
    sigma(c_sy, {1});
    sigma(c_sz, {2});
    out.push_back(std::move(cp));
  }
  return out;
}

std::string OdmCrsLine(const std::string& line) {
  const std::string s = Trim(line);
  // "WGS84 UTM 33N" (ODM's own short form), also "WGS84 UTM 33 N".
  static const std::regex utm(R"(^WGS\s*-?\s*84\s+UTM\s+(\d{1,2})\s*([NS])$)", std::regex::icase);
  std::smatch m;
  if (std::regex_match(s, m, utm)) {
    const int zone = std::stoi(m[1].str());
    if (zone < 1 || zone > 60) throw InputError("UTM zone " + m[1].str() + " outside 1..60");
    const bool north = std::toupper(static_cast<unsigned char>(m[2].str()[0])) == 'N';
    return "EPSG:" + std::to_string((north ? 32600 : 32700) + zone);
  }
  // ODM writes bare "+proj=..." strings; PROJ needs "+type=crs" to read them as a CRS.
  if (StartsWith(s, "+proj") && s.find("+type=crs") == std::string::npos) return s + " +type=crs";
  return s;
}

namespace {

bool LooksLikeCrs(const std::string& line) {
  const std::string s = ToLower(Trim(line));
  return StartsWith(s, "epsg:") || StartsWith(s, "+proj") || StartsWith(s, "wgs84") ||
         StartsWith(s, "wgs 84") || StartsWith(s, "projcs[") || StartsWith(s, "geogcs[") ||
         StartsWith(s, "projcrs[") || StartsWith(s, "geogcrs[");
}

std::string Key(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f", p.x(), p.y(), p.z());
  return buf;
}

}  // namespace

std::vector<ControlPoint> ReadOdmGcpList(const fs::path& file, const Project& project,
                                         const ControlImportOptions& options) {
  ThrowIfBad(options, file);
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(Location{name, 0, ""},
                     std::string("cannot open file: ") + std::strerror(errno));
  std::string line;
  int n = 0;
  std::optional<internal::MapTransform> transform;
  std::vector<ControlPoint> out;
  std::map<std::string, size_t> index;                     // id or coordinate key -> out index
  std::set<std::pair<std::string, std::string>> observed;  // (point, image)
  std::set<std::string> existing;
  for (const auto& cp : project.control_points) existing.insert(cp.id);
  const double shift = options.odm_pixel_origin_corner ? -0.5 : 0.0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1 && StartsWith(line, "\xEF\xBB\xBF")) line.erase(0, 3);
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    if (!transform) {
      // The first line names the CRS of every coordinate in the file.
      std::string crs;
      try {
        crs = OdmCrsLine(trimmed);
      } catch (const InputError& e) {
        throw InputError(Location{name, n, "CRS"}, e.what());
      }
      transform.emplace(MakeTransform(crs, project, Location{name, n, "CRS '" + crs + "'"}));
      continue;
    }
    const auto f = SplitWhitespace(trimmed);
    static const char* kFields[] = {"x", "y", "z", "px", "py", "image"};
    if (f.size() < 6)
      throw InputError(Location{name, n, ""}, "expected 'x y z px py image [id]', got " +
                                                  std::to_string(f.size()) + " fields (missing '" +
                                                  kFields[f.size()] + "')");
    double v[5];
    for (int i = 0; i < 5; ++i) {
      const auto d = ParseDouble(f[i]);
      const Location where{name, n, std::string("field '") + kFields[i] + "'"};
      if (!d) throw InputError(where, "'" + f[i] + "' is not a number");
      if (!std::isfinite(*d)) throw InputError(where, "'" + f[i] + "' is not a finite number");
      v[i] = *d;
    }
    const std::string& image = f[5];
    const Image* im = project.FindImage(image);
    if (!im)
      throw InputError(Location{name, n, "image '" + image + "'"},
                       "not found among the project's images");
    const Eigen::Vector3d p(v[0], v[1], v[2]);
    const std::string key = f.size() >= 7 ? f[6] : Key(p);
    auto it = index.find(key);
    if (it == index.end()) {
      ControlPoint cp;
      cp.id = f.size() >= 7 ? f[6] : "gcp_" + std::to_string(out.size() + 1);
      if (existing.count(cp.id))
        throw InputError(Location{name, n, "point '" + cp.id + "'"},
                         "duplicate point id (already in the project)");
      cp.type = PointType::kGcp;
      cp.xyz = transform->Apply(p, Location{name, n, ""});
      cp.sigma = options.default_sigma;
      it = index.emplace(key, out.size()).first;
      out.push_back(std::move(cp));
    } else {
      // The same id must keep the same coordinates; a typo otherwise silently moves a GCP.
      const Eigen::Vector3d q = transform->Apply(p, Location{name, n, ""});
      if ((q - out[it->second].xyz).norm() > 1e-3)
        throw InputError(Location{name, n, "point '" + out[it->second].id + "'"},
                         "coordinates differ from an earlier line of the same point");
    }
    ControlPoint& cp = out[it->second];
    if (!observed.emplace(cp.id, image).second)
      throw InputError(Location{name, n, "point '" + cp.id + "'"},
                       "observed twice in image '" + image + "'");
    cp.observations.push_back(
        Observation{image, {v[3] + shift, v[4] + shift}, options.odm_sigma_px});
  }
  if (!transform) throw InputError(Location{name, 0, ""}, "empty file (no CRS line)");
  return out;
}

std::vector<ControlPoint> ReadControlFile(const fs::path& file, const Project& project,
                                          const ControlImportOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(Location{file.string(), 0, ""},
                     std::string("cannot open file: ") + std::strerror(errno));
  std::string line;
  while (std::getline(in, line)) {
    if (StartsWith(line, "\xEF\xBB\xBF")) line.erase(0, 3);
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    return LooksLikeCrs(t) ? ReadOdmGcpList(file, project, options)
                           : ReadControlCsv(file, project, options);
  }
  throw InputError(Location{file.string(), 0, ""}, "empty file");
}

}  // namespace aerotri
