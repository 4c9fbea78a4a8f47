// Features on a 136 MP image (issue 17): a 14,000 x 9,700 grey GeoTIFF with texture (512 x 512
// tiles, deflate, like the synthetic surveys) extracted with 1 and 2 threads, each run in its
// own process so that its peak resident memory (getrusage of the child) is the extraction's.
// Prints wall time, CPU time, keypoints and peak RSS; asserts only that both thread counts give
// the same features (sift.h: the output does not depend on the thread count). The peak per
// thread is stated in core/features/sift.h.
#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/features/sift.h"
#include "tests/unit/test_features_support.h"

namespace aerotri {
namespace {

constexpr int kWidth = 14000, kHeight = 9700;

void WriteTexturedTiff(const std::filesystem::path& path) {
  GDALAllRegister();
  GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
  ASSERT_NE(gtiff, nullptr);
  char** opts = nullptr;
  opts = CSLSetNameValue(opts, "TILED", "YES");
  opts = CSLSetNameValue(opts, "BLOCKXSIZE", "512");
  opts = CSLSetNameValue(opts, "BLOCKYSIZE", "512");
  opts = CSLSetNameValue(opts, "COMPRESS", "DEFLATE");
  GDALDataset* ds = gtiff->Create(path.c_str(), kWidth, kHeight, 1, GDT_Byte, opts);
  CSLDestroy(opts);
  ASSERT_NE(ds, nullptr);
  constexpr int kStrip = 512;  // texture drawn strip by strip: the writer holds 7 MB
  for (int y = 0; y < kHeight; y += kStrip) {
    const int h = std::min(kStrip, kHeight - y);
    cv::Mat strip = testing::MakeTexture(kWidth, h, 1000 + y);
    ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, y, kWidth, h, strip.data, kWidth, h,
                                             GDT_Byte, 0, static_cast<GSpacing>(strip.step)),
              CE_None);
  }
  GDALClose(ds);
}

struct Measured {
  double wall_s = 0, cpu_s = 0, peak_rss_mb = 0;
  unsigned long long keypoints = 0, checksum = 0;
};

// Extracts in a child process; the child's rusage gives its peak RSS and CPU time.
Measured ExtractInChild(const std::filesystem::path& image, int threads) {
  int fd[2];
  EXPECT_EQ(pipe(fd), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    SiftOptions o;
    o.num_threads = threads;
    const FeatureSet f = ExtractSiftFromFile(image, o);
    unsigned long long sum = 1469598103934665603ull;  // FNV-1a of positions and descriptors
    auto mix = [&sum](const void* p, size_t n) {
      for (size_t i = 0; i < n; ++i)
        sum = (sum ^ static_cast<const uint8_t*>(p)[i]) * 1099511628211ull;
    };
    mix(f.keypoints.data(), f.keypoints.size() * sizeof(Keypoint));
    mix(f.descriptors.data(), f.descriptors.size());
    const unsigned long long out[2] = {f.keypoints.size(), sum};
    if (write(fd[1], out, sizeof out) != sizeof out) _exit(3);
    _exit(0);
  }
  close(fd[1]);
  Measured m;
  unsigned long long in[2] = {0, 0};
  EXPECT_EQ(read(fd[0], in, sizeof in), static_cast<ssize_t>(sizeof in));
  close(fd[0]);
  int status = 0;
  rusage ru{};
  EXPECT_EQ(wait4(pid, &status, 0, &ru), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.cpu_s =
      ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  m.peak_rss_mb = ru.ru_maxrss / 1024.0;
  m.keypoints = in[0];
  m.checksum = in[1];
  return m;
}

TEST(BenchFeatures, Image136MpTimeAndPeakMemory) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("aerotri_bench_features_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto image = dir / "136mp.tif";
  WriteTexturedTiff(image);
  if (HasFatalFailure()) return;
  const SiftOptions defaults;
  std::printf("features, %d x %d px (%.0f MP) grey GeoTIFF, tile_size %d, max_features %d\n",
              kWidth, kHeight, kWidth * 1e-6 * kHeight, defaults.tile_size, defaults.max_features);
  std::printf("%8s %10s %10s %10s %14s\n", "threads", "wall s", "cpu s", "keypoints",
              "peak RSS MB");
  Measured first;
  for (int threads : {1, 2}) {
    const Measured m = ExtractInChild(image, threads);
    std::printf("%8d %10.1f %10.1f %10llu %14.0f\n", threads, m.wall_s, m.cpu_s, m.keypoints,
                m.peak_rss_mb);
    std::fflush(stdout);
    EXPECT_GT(m.keypoints, 0u);
    if (threads == 1)
      first = m;
    else
      EXPECT_EQ(m.checksum, first.checksum) << "features depend on the thread count";
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aerotri
