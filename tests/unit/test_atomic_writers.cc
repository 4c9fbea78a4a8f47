// Issue 15, "writes are atomic": the exports and the generator's rasters replace a file only
// when the new one is complete. A write that fails midway (here: the file-size limit, EFBIG,
// after 4 KiB) leaves the old file byte for byte and no temporary file. The old writers
// (std::ofstream with trunc, GDAL Create on the target) had truncated the old file first.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/pipeline/export.h"
#include "core/synth/survey_io.h"
#include "core/util/error.h"
#include "tests/support/temp_files.h"

namespace aerotri {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  return test::FreshTempDir("aerotri_atomic_writers_" + name);
}

// Runs f with the file-size limit at `bytes` (SIGXFSZ ignored: writes fail with EFBIG).
template <typename F>
void WithFileSizeLimit(rlim_t bytes, F f) {
  struct rlimit saved {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto* const old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = bytes;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  f();
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
}

synth::GeoRaster Raster(int n, float value) {
  synth::GeoRaster r;
  r.crs = "EPSG:32632";
  r.x0 = 500000;
  r.y0 = 5200000;
  r.cols = r.rows = n;
  r.values.resize(size_t(n) * n);
  for (size_t i = 0; i < r.values.size(); ++i) r.values[i] = value + float(i % 977) * 0.37f;
  return r;
}

TEST(AtomicWriters, AnExportFailingMidwayKeepsTheOldFile) {
  const fs::path dir = FreshDir("export");
  const std::string old_text(20000, 'o');
  pipeline::WriteTextFile(dir / "poses.csv", old_text);
  bool threw = false;
  WithFileSizeLimit(4096, [&] {
    try {
      pipeline::WriteTextFile(dir / "poses.csv", std::string(100000, 'n'));
    } catch (const InputError& e) {
      threw = true;
      EXPECT_NE(std::string(e.what()).find("poses.csv"), std::string::npos) << e.what();
    }
  });
  EXPECT_TRUE(threw);
  EXPECT_EQ(test::ReadBytes(dir / "poses.csv"), old_text);
  EXPECT_EQ(test::FileNames(dir), std::vector<std::string>{"poses.csv"});
  pipeline::WriteTextFile(dir / "poses.csv", "new");
  EXPECT_EQ(test::ReadBytes(dir / "poses.csv"), "new");
}

TEST(AtomicWriters, AGeoTiffFailingMidwayKeepsTheOldRaster) {
  const fs::path dir = FreshDir("geotiff");
  synth::WriteGeoTiff(Raster(64, 100.0f), dir / "dtm.tif");
  const std::string old_bytes = test::ReadBytes(dir / "dtm.tif");
  ASSERT_GT(old_bytes.size(), 1000u);
  bool threw = false;
  WithFileSizeLimit(4096, [&] {
    try {
      synth::WriteGeoTiff(Raster(1024, 200.0f), dir / "dtm.tif");  // ~ 4 MB of floats
    } catch (const InputError& e) {
      threw = true;
      EXPECT_NE(std::string(e.what()).find("dtm.tif"), std::string::npos) << e.what();
    }
  });
  EXPECT_TRUE(threw);
  EXPECT_EQ(test::ReadBytes(dir / "dtm.tif"), old_bytes);
  EXPECT_EQ(test::FileNames(dir), std::vector<std::string>{"dtm.tif"});
}

}  // namespace
}  // namespace aerotri
