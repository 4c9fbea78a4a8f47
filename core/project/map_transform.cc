#include "core/project/map_transform.h"

namespace aerotri::internal {

geo::CrsTransform MapTransform::Make(const std::string& a, const std::string& b,
                                     const Location& where) {
  try {
    return geo::CrsTransform(a, b);
  } catch (const InputError& e) {
    throw InputError(where, e.what());
  }
}

MapTransform::MapTransform(const std::string& from, const std::string& to, const Location& where)
    : identity_(geo::ExpandCrsShorthand(from) == geo::ExpandCrsShorthand(to)),
      to_wgs84_(Make(geo::ExpandCrsShorthand(from), geo::kWgs84, where)),
      from_wgs84_(Make(geo::kWgs84, geo::ExpandCrsShorthand(to), where)) {}

Eigen::Vector3d MapTransform::Apply(const Eigen::Vector3d& p, const Location& where) const {
  if (identity_) return p;
  try {
    const Eigen::Vector3d q = from_wgs84_.Apply(to_wgs84_.Apply(p));
    if (!q.allFinite()) throw InputError("outside the CRS's domain");
    return q;
  } catch (const InputError& e) {
    throw InputError(where, std::string("coordinates cannot be transformed: ") + e.what());
  }
}

}  // namespace aerotri::internal
