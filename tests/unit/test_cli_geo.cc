// aerotri-cli geo: the acceptance command of the foundation issue, through the real binary.

#include <gtest/gtest.h>

#include <string>

#include "core/geo/geodesy.h"
#include "core/util/strings.h"
#include "tests/support/run_cli.h"

using aerotri::test::CliOutput;
using aerotri::test::RunCli;

TEST(CliGeo, ViennaToUtm33) {
  const CliOutput r = RunCli("geo --from wgs84 --to utm 48.2082 16.3738 200");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto f = aerotri::SplitWhitespace(r.out);
  ASSERT_EQ(f.size(), 3u) << r.out;
  // Four decimals, as DESIGN.md §5 fixes.
  EXPECT_EQ(f[0].size() - f[0].find('.') - 1, 4u);
  // The CLI goes through PROJ; GeographicLib's Krueger series is the independent reference.
  const aerotri::geo::UtmResult ref = aerotri::geo::ToUtm(48.2082, 16.3738);
  EXPECT_EQ(ref.zone, 33);
  EXPECT_NEAR(std::stod(f[0]), ref.easting, 1e-3) << r.out;
  EXPECT_NEAR(std::stod(f[1]), ref.northing, 1e-3) << r.out;
  EXPECT_EQ(f[2], "200.0000");
}

TEST(CliGeo, GeographicIsPrintedLatLonWithNineDecimals) {
  const CliOutput r = RunCli("geo --from ecef --to wgs84 6378137 0 0");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "0.000000000 0.000000000 0.0000\n");
}

TEST(CliGeo, BadInputExitsOneAndNamesIt) {
  CliOutput r = RunCli("geo --from EPSG:123456789 --to wgs84 1 2 3");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("EPSG:123456789"), std::string::npos) << r.out;
  r = RunCli("geo --from wgs84 --to utm 48.2 nan 200");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("'nan'"), std::string::npos) << r.out;
}
