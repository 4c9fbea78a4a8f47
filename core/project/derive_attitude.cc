// Attitude priors from XMP and from the flight path (derive_attitude.h).

#include "core/project/derive_attitude.h"

#include <algorithm>
#include <cmath>

#include "core/util/error.h"
#include "core/util/log.h"
#include "core/util/strings.h"

namespace aerotri {

namespace fs = std::filesystem;

namespace {
constexpr double kDeg = M_PI / 180.0;

// Angle between two horizontal directions, degrees in [0, 180].
double AngleDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b)) / kDeg;
}
}  // namespace

std::vector<std::string> DeriveAttitudeOptions::Check() const {
  std::vector<std::string> p;
  if (!(strip_pitch_deg >= 0 && strip_pitch_deg <= 90))
    p.push_back("strip_pitch_deg must be in [0, 90] (0 = nadir, 90 = horizon)");
  for (const auto& [name, s] : {std::pair{"gimbal_sigma_deg", gimbal_sigma_deg},
                                {"flight_sigma_deg", flight_sigma_deg},
                                {"camera_xmp_sigma_deg", camera_xmp_sigma_deg},
                                {"strip_sigma_deg", strip_sigma_deg}})
    if (!(s.minCoeff() > 0) || !s.allFinite())
      p.push_back(std::string(name) + " must be positive (degrees)");
  if (!(turn_deg > 0 && turn_deg < 180)) p.push_back("turn_deg must be in (0, 180)");
  if (!(min_baseline_m >= 0)) p.push_back("min_baseline_m must not be negative");
  if (!(max_gap_factor > 1)) p.push_back("max_gap_factor must be above 1");
  if (!(max_time_gap_s > 0)) p.push_back("max_time_gap_s must be positive (seconds)");
  return p;
}

std::vector<std::optional<double>> StripHeadingsDeg(const std::vector<Eigen::Vector2d>& en,
                                                    const DeriveAttitudeOptions& o,
                                                    const std::vector<double>* times) {
  const size_t n = en.size();
  std::vector<std::optional<double>> out(n);
  if (n < 2) return out;
  // Median spacing of the moving steps: the scale for "a gap = another strip".
  std::vector<double> steps;
  for (size_t k = 0; k + 1 < n; ++k)
    if (const double l = (en[k + 1] - en[k]).norm(); l >= o.min_baseline_m && l > 0)
      steps.push_back(l);
  if (steps.empty()) return out;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double max_step = o.max_gap_factor * steps[steps.size() / 2];
  auto gap = [&](size_t k) {  // k -> k + 1
    if (times && k + 1 < times->size() &&
        std::abs((*times)[k + 1] - (*times)[k]) > o.max_time_gap_s)
      return true;
    return (en[k + 1] - en[k]).norm() > max_step;
  };
  // The nearest exposure before / after i that is far enough to give a direction, without
  // crossing a gap; -1 if none.
  auto previous = [&](size_t i) -> long {
    for (size_t j = i; j-- > 0;) {
      if (gap(j)) return -1;
      if ((en[i] - en[j]).norm() >= std::max(o.min_baseline_m, 1e-9)) return long(j);
    }
    return -1;
  };
  auto following = [&](size_t i) -> long {
    for (size_t j = i + 1; j < n; ++j) {
      if (gap(j - 1)) return -1;
      if ((en[j] - en[i]).norm() >= std::max(o.min_baseline_m, 1e-9)) return long(j);
    }
    return -1;
  };
  auto bearing = [](const Eigen::Vector2d& d) { return std::atan2(d.x(), d.y()) / kDeg; };
  for (size_t i = 0; i < n; ++i) {
    const long p = previous(i), f = following(i);
    if (p < 0 && f < 0) continue;
    if (p < 0) {
      out[i] = bearing(en[size_t(f)] - en[i]);
      continue;
    }
    if (f < 0) {
      out[i] = bearing(en[i] - en[size_t(p)]);
      continue;
    }
    const Eigen::Vector2d a = en[i] - en[size_t(p)], b = en[size_t(f)] - en[i];
    if (AngleDeg(a, b) < o.turn_deg) {
      out[i] = bearing(en[size_t(f)] - en[size_t(p)]);
      continue;
    }
    // A turn. The exposure belongs to the leg that runs straight through it: the side whose
    // next step continues in the same direction (the last frame of a leg has a straight past,
    // the first frame of the next leg a straight future). If that does not decide, the nearer
    // neighbour is more likely on the same leg.
    const long pp = previous(size_t(p)), ff = following(size_t(f));
    const bool straight_before =
        pp >= 0 && AngleDeg(en[size_t(p)] - en[size_t(pp)], a) < o.turn_deg;
    const bool straight_after = ff >= 0 && AngleDeg(en[size_t(ff)] - en[size_t(f)], b) < o.turn_deg;
    if (straight_before != straight_after)
      out[i] = bearing(straight_before ? a : b);
    else
      out[i] = bearing(a.norm() <= b.norm() ? a : b);
  }
  return out;
}

DerivedAttitudes DeriveMissingAttitudes(Project& project, const DeriveAttitudeOptions& o,
                                        Progress& progress) {
  if (const auto problems = o.Check(); !problems.empty()) {
    std::string m = "attitude priors: ";
    for (size_t i = 0; i < problems.size(); ++i) m += (i ? "; " : "") + problems[i];
    throw InputError(m);
  }
  DerivedAttitudes out;
  std::vector<size_t> need;
  for (size_t i = 0; i < project.images.size(); ++i) {
    const Image& im = project.images[i];
    if (im.gps && im.gps->IsFinite() && !im.attitude) need.push_back(i);
  }
  if (need.empty()) return out;
  const geo::Georeference georef = MakeGeoreference(project);
  auto where = [&](const Image& im) {
    return Location{project.file.string(), 0, "image '" + im.name + "'"};
  };
  auto enu_of = [&](const Image& im) {
    try {
      return georef.MapToEnu(im.gps->xyz);
    } catch (const InputError& e) {
      throw InputError(where(im), e.what());
    }
  };
  auto set = [&](size_t i, const CameraYawPitchRoll& ypr, const Eigen::Vector3d& sigma,
                 const std::string& source) {
    Image& im = project.images[i];
    const Eigen::Matrix3d R = CameraRotationFromYpr(ypr, georef.R_enu_from_local_ned(enu_of(im)));
    AttitudeFix fix;
    fix.opk = OpkFromCameraRotation(R, georef.R_enu_from_grid(im.gps->xyz));
    fix.sigma_deg = sigma;
    fix.source = source;
    im.attitude = fix;
    ++out.by_source[source];
  };

  // 1. XMP.
  if (o.use_xmp) {
    for (size_t k = 0; k < need.size(); ++k) {
      progress.ThrowIfCancelled();
      progress.Report(0.9 * double(k) / double(need.size()), "reading XMP attitudes");
      const Image& im = project.images[need[k]];
      const fs::path file = project.Resolve(im.path);
      std::error_code ec;
      if (!fs::exists(file, ec)) continue;  // validation names the missing file
      const auto x = ReadXmpAttitude(file);
      if (!x) continue;
      const Eigen::Vector3d& sigma = x->source == "xmp-dji-flight"         ? o.flight_sigma_deg
                                     : StartsWith(x->source, "xmp-camera") ? o.camera_xmp_sigma_deg
                                                                           : o.gimbal_sigma_deg;
      set(need[k], x->ypr, sigma, x->source);
    }
  }

  // 2. Strip heading, over every exposure with GPS (those with an attitude are strip members too).
  if (o.use_strip_heading) {
    std::map<std::string, std::vector<size_t>> groups;
    for (size_t i = 0; i < project.images.size(); ++i) {
      const Image& im = project.images[i];
      if (im.gps && im.gps->IsFinite()) groups[im.group].push_back(i);
    }
    for (auto& [group, members] : groups) {
      // Exposure times: the project's, else EXIF DateTimeOriginal, for every member or none.
      std::map<size_t, double> time;
      for (size_t i : members)
        if (project.images[i].time) time[i] = *project.images[i].time;
      if (time.size() != members.size()) {
        time.clear();
        for (size_t i : members) {
          const fs::path file = project.Resolve(project.images[i].path);
          std::error_code ec;
          if (project.images[i].path.empty() || !fs::exists(file, ec)) break;
          const auto t = ReadExifExposureTime(file);
          if (!t) break;
          time[i] = *t;
        }
        if (time.size() != members.size()) time.clear();
      }
      const bool timed = !time.empty();
      std::stable_sort(members.begin(), members.end(), [&](size_t a, size_t b) {
        if (timed && time.at(a) != time.at(b)) return time.at(a) < time.at(b);
        return project.images[a].name < project.images[b].name;
      });
      std::vector<Eigen::Vector2d> en;
      std::vector<double> t;
      for (size_t i : members) {
        en.push_back(enu_of(project.images[i]).head<2>());
        if (timed) t.push_back(time.at(i));
      }
      const auto headings = StripHeadingsDeg(en, o, timed ? &t : nullptr);
      for (size_t k = 0; k < members.size(); ++k) {
        const size_t i = members[k];
        if (project.images[i].attitude || !headings[k]) continue;
        // The bearing is in the ENU frame of the project origin; yaw is from true north at the
        // camera (they differ by the convergence of the meridians, ~1e-5 deg per metre east).
        const double a = *headings[k] * kDeg;
        const Eigen::Matrix3d R_enu_from_ned =
            georef.R_enu_from_local_ned(enu_of(project.images[i]));
        const Eigen::Vector3d d_ned =
            R_enu_from_ned.transpose() * Eigen::Vector3d(std::sin(a), std::cos(a), 0.0);
        const double yaw = std::atan2(d_ned.y(), d_ned.x()) / kDeg;
        set(i, CameraYawPitchRoll{yaw, o.strip_pitch_deg, 0.0}, o.strip_sigma_deg, "strip-heading");
      }
    }
  }

  for (size_t i : need)
    if (!project.images[i].attitude) out.without.push_back(project.images[i].name);
  for (const auto& [source, count] : out.by_source)
    LogInfo("attitude priors: " + std::to_string(count) + " images from " + source);
  if (!out.without.empty())
    LogWarning("attitude priors: " + std::to_string(out.without.size()) +
               " images with GPS got none (no XMP attitude and no neighbouring exposure), e.g. '" +
               out.without.front() + "'");
  progress.Report(1.0, "attitude priors");
  return out;
}

}  // namespace aerotri
