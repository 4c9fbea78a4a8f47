#pragma once
// What the matching stage needs besides the matchers, without a project or a workspace: the
// schemas of its settings, the DEM as a matcher scene, and the statistics in report.json form
// (DESIGN.md §6 "matching"). The project and the workspace are adapted to the matchers by
// core/pipeline/matching_inputs.h.
//
// Settings: the sections "features" (SiftSchema) and "matching" (MatchingSchema) of a
// project's settings; docs/settings.md lists their keys.

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/features/sift.h"
#include "core/matching/matcher.h"
#include "core/project/option_schema.h"

namespace aerotri::dem {
class DemSurface;
}

namespace aerotri::matching {

// The one description of the "features" and "matching" sections.
const schema::Schema<SiftOptions>& SiftSchema();
const schema::Schema<MatchingOptions>& MatchingSchema();

// A SceneModel over a DEM TIN (core/dem), ENU metres. Thread-safe (the TIN is immutable).
// Bound: a coarse XY grid (about 16 faces per cell, built in the constructor) holds per cell
// the height range of the faces whose XY boxes touch it and their largest slope; a box's bound
// is the union over the cells it touches.
class DemScene final : public SceneModel {
 public:
  explicit DemScene(std::shared_ptr<const dem::DemSurface> surface);
  std::optional<Eigen::Vector3d> Intersect(const Eigen::Vector3d& origin,
                                           const Eigen::Vector3d& direction) const override;
  std::optional<double> Height(double x, double y) const override;
  std::optional<SurfaceBound> Bound(const Eigen::AlignedBox2d& box) const override;
  std::string Name() const override { return "dem"; }

 private:
  int CellX(double x) const;
  int CellY(double y) const;

  std::shared_ptr<const dem::DemSurface> surface_;
  Eigen::AlignedBox2d extent_;
  double cell_ = 1.0;
  int cols_ = 0, rows_ = 0;
  std::vector<SurfaceBound> cells_;  // row-major; min_z > max_z: no face touches the cell
  std::optional<SurfaceBound> all_;  // the union over all cells (boxes covering the extent)
};

// DESIGN.md §6 "matching" object (+ timings and pair counts).
nlohmann::json StatisticsToJson(const MatchingStatistics& s);

}  // namespace aerotri::matching
