#pragma once
// Measured control-point observations against the generator's true projections (truth.json of
// a synthetic survey), for the tests of `aerotri-cli measure` (test_measure_cli, test_e2e_measure).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/project/project.h"

namespace aerotri::test {

// (point id, image name) -> the true pixel.
using TrueProjections = std::map<std::pair<std::string, std::string>, Eigen::Vector2d>;

inline TrueProjections ReadTrueProjections(const std::filesystem::path& truth_json) {
  std::ifstream in(truth_json);
  const nlohmann::json t = nlohmann::json::parse(in);
  TrueProjections out;
  for (const auto& p : t["points"])
    for (const auto& o : p["observations"])
      out[{p["id"].get<std::string>(), o["image"].get<std::string>()}] =
          Eigen::Vector2d(o["x"].get<double>(), o["y"].get<double>());
  return out;
}

struct MeasureErrors {
  std::vector<double> errors;  // px, ascending, of the observations with a true projection
  int within_02 = 0;           // errors <= 0.2 px
  int hidden = 0;              // observations in images where the generator found it hidden
  double rms_normalised = 0;   // sqrt(mean(e^2 / (2 sigma^2)))
  double median() const { return errors.empty() ? NAN : errors[errors.size() / 2]; }
};

// Every observation of every control point of `project` (measured ones: the caller filters).
inline MeasureErrors CompareWithTruth(const Project& project, const TrueProjections& truth) {
  MeasureErrors m;
  double chi2 = 0;
  for (const ControlPoint& cp : project.control_points)
    for (const Observation& o : cp.observations) {
      const auto it = truth.find({cp.id, o.image});
      if (it == truth.end()) {
        ++m.hidden;
        continue;
      }
      const double e = (o.px - it->second).norm();
      m.errors.push_back(e);
      m.within_02 += e <= 0.2;
      chi2 += e * e / (2 * o.sigma_px * o.sigma_px);
    }
  std::sort(m.errors.begin(), m.errors.end());
  m.rms_normalised = std::sqrt(chi2 / double(std::max<size_t>(1, m.errors.size())));
  return m;
}

}  // namespace aerotri::test
