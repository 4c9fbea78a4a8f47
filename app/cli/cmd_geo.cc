// aerotri-cli geo --from CRS --to CRS A B C
// Geographic coordinates are read and printed as latitude longitude height; everything else in
// the CRS's easting/northing (or X/Y/Z) order. Metres with 4 decimals, degrees with 9.
// CRS arguments are anything geo::NormalizeCrs reads (EPSG codes, PROJ strings with or without
// +type=crs, WKT1/ESRI/WKT2, the path of a .prj/.wkt file, shorthands). Which CRS PROJ
// understood goes to stderr ("geo: from ..."), so stdout stays the one line "A' B' C'".
// Heights: a 2D CRS's heights are WGS 84 ellipsoidal (geo::CrsTransform), so "--from egm96
// --to utm" adds the geoid undulation; stderr says which height each side has ("geo: height:
// EGM96 height -> WGS 84 ellipsoidal height (2D CRS)"). A point far outside a CRS's area of use
// (or its projection's domain) is an error (exit 1); a little outside, a warning on stderr.

#include <cstdio>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/geo/crs.h"
#include "core/geo/geodesy.h"
#include "core/util/error.h"
#include "core/util/log.h"
#include "core/util/strings.h"

namespace aerotri::cli {
namespace {

Eigen::Vector3d ToGisOrder(const geo::CrsInfo& info, const Eigen::Vector3d& user) {
  if (info.kind == geo::CrsKind::kGeographic) return {user.y(), user.x(), user.z()};
  return user;
}

int RunGeo(const Argv& argv, Progress&) {
  const char* usage = "geo --from CRS --to CRS A B C";
  Args args("geo", argv, {"from", "to"});
  args.RequirePositional(3, usage);
  const auto from_arg = args.Get("from"), to_arg = args.Get("to");
  if (!from_arg || !to_arg)
    throw InputError(std::string("aerotri-cli ") + usage + ": --from and --to are required");

  Eigen::Vector3d input;
  for (int i = 0; i < 3; ++i) {
    auto v = ParseFiniteDouble(args.positional()[i]);
    if (!v)
      throw InputError("aerotri-cli geo: coordinate " + std::to_string(i + 1) + " '" +
                       args.positional()[i] + "' is not a finite number");
    input[i] = *v;
  }
  if (geo::IsBareUtmShorthand(*from_arg))
    throw InputError("aerotri-cli geo: --from utm needs a zone, e.g. utm33n or EPSG:32633");

  const geo::CrsInfo from = geo::DescribeCrs(*from_arg);
  const Eigen::Vector3d p = ToGisOrder(from, input);

  std::string to_def = *to_arg;
  if (geo::IsBareUtmShorthand(to_def)) {
    // Zone from the point itself.
    const Eigen::Vector3d ll = geo::CrsTransform(from.definition, geo::kWgs84).Apply(p);
    to_def = geo::UtmEpsgFor(ll.y(), ll.x());
  }
  const geo::CrsInfo to = geo::DescribeCrs(to_def);
  LogInfo("geo: from " + from.summary);
  LogInfo("geo: to " + to.summary);
  LogInfo("geo: height: " + from.heights + " -> " + to.heights);
  std::string warning;
  const Eigen::Vector3d r = geo::CrsTransform(from.definition, to.definition).Apply(p, &warning);
  if (!warning.empty()) LogWarning("geo: " + warning);
  if (to.kind == geo::CrsKind::kGeographic)
    std::printf("%.9f %.9f %.4f\n", r.y(), r.x(), r.z());
  else
    std::printf("%.4f %.4f %.4f\n", r.x(), r.y(), r.z());
  return 0;
}

const CommandRegistration kRegistration(
    {"geo", "geo --from CRS --to CRS A B C",
     "transform one point (metres: 4 decimals, degrees: 9; geographic as lat lon h)", &RunGeo});
}  // namespace

}  // namespace aerotri::cli
