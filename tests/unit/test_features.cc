// SIFT extraction: geometric correctness against a known homography, tiling vs whole image,
// GDAL tile reading, caps and scale filters, descriptor quantisation, incremental stage.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/features/sift.h"
#include "core/pipeline/feature_store.h"
#include "core/util/error.h"
#include "tests/unit/test_features_support.h"

namespace aerotri {
namespace {

GrayImageView View(const cv::Mat& m) {
  return {m.data, m.cols, m.rows, m.step};
}

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("aerotri_features_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

int SquaredDistance(const uint8_t* a, const uint8_t* b) {
  int s = 0;
  for (int i = 0; i < kDescriptorDim; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

// Brute-force ratio-test matches a -> b (indices).
std::vector<std::pair<size_t, size_t>> BruteForce(const FeatureSet& a, const FeatureSet& b) {
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t i = 0; i < a.size(); ++i) {
    int best = INT32_MAX, second = INT32_MAX;
    size_t bi = 0;
    for (size_t j = 0; j < b.size(); ++j) {
      const int d = SquaredDistance(a.Descriptor(i), b.Descriptor(j));
      if (d < best) {
        second = best;
        best = d;
        bi = j;
      } else if (d < second) {
        second = d;
      }
    }
    if (best < 0.36 * second) out.emplace_back(i, bi);
  }
  return out;
}

TEST(Features, QuantizedDescriptorIsUnitVectorTimes512) {
  float d[kDescriptorDim];
  for (int i = 0; i < kDescriptorDim; ++i) d[i] = static_cast<float>((i * 37) % 11);
  uint8_t q[kDescriptorDim];
  for (auto norm : {DescriptorNormalization::kL2, DescriptorNormalization::kL1Root}) {
    QuantizeDescriptor(d, norm, q);
    double n2 = 0;
    for (int i = 0; i < kDescriptorDim; ++i) n2 += q[i] * q[i];
    EXPECT_NEAR(std::sqrt(n2) / kDescriptorScale, 1.0, 0.01);
  }
  // RootSIFT: component i is sqrt(d_i / sum d).
  double sum = 0;
  for (float v : d) sum += v;
  EXPECT_NEAR(q[5], std::lround(512 * std::sqrt(d[5] / sum)), 1);
}

TEST(Features, MatchesFollowKnownHomography) {
  const cv::Mat a = testing::MakeTexture(800, 600, 1);
  // Rotation by 20 deg, scale 0.9 about the centre, shift (15, -10).
  cv::Mat H = cv::getRotationMatrix2D(cv::Point2f(400, 300), 20, 0.9);
  H.push_back(cv::Mat((cv::Mat_<double>(1, 3) << 0, 0, 1)));
  H.at<double>(0, 2) += 15;
  H.at<double>(1, 2) -= 10;
  cv::Mat b;
  cv::warpPerspective(a, b, H, a.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 128);
  SiftOptions o;
  o.max_features = 3000;
  const FeatureSet fa = ExtractSift(View(a), o), fb = ExtractSift(View(b), o);
  ASSERT_GT(fa.size(), 1000u);
  ASSERT_GT(fb.size(), 1000u);
  const auto m = BruteForce(fa, fb);
  ASSERT_GT(m.size(), 300u);
  size_t good = 0;
  for (auto [i, j] : m) {
    const auto& p = fa.keypoints[i];
    const double w = H.at<double>(2, 0) * p.x + H.at<double>(2, 1) * p.y + H.at<double>(2, 2);
    const double x = (H.at<double>(0, 0) * p.x + H.at<double>(0, 1) * p.y + H.at<double>(0, 2)) / w;
    const double y = (H.at<double>(1, 0) * p.x + H.at<double>(1, 1) * p.y + H.at<double>(1, 2)) / w;
    if (std::hypot(x - fb.keypoints[j].x, y - fb.keypoints[j].y) < 1.5) ++good;
  }
  EXPECT_GT(static_cast<double>(good) / m.size(), 0.9) << good << " of " << m.size();
}

// Gaussian blobs at known sub-pixel centres (pixel (0,0) is the centre of the first pixel,
// DESIGN.md frames): the keypoints lie on the centres without a systematic offset. OpenCV's
// own keypoints lie a quarter pixel off (sift.cc); a constant offset in every image is what a
// bundle adjustment with a fixed calibration cannot absorb.
TEST(Features, KeypointsHaveNoPositionBias) {
  for (const double blob_sigma : {1.6, 3.0, 6.0}) {
    const int spacing = 48, n = 10, size = spacing * n;
    cv::Mat img(size, size, CV_8U);
    std::vector<cv::Point2d> centres;
    for (int by = 0; by < n; ++by)
      for (int bx = 0; bx < n; ++bx)
        centres.push_back(
            {spacing * (bx + 0.5) + 0.13 * bx - 0.6, spacing * (by + 0.5) + 0.09 * by});
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const cv::Point2d& c = centres[(y / spacing) * n + x / spacing];
        const double d2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
        img.at<uint8_t>(y, x) =
            cv::saturate_cast<uint8_t>(30 + 200 * std::exp(-d2 / (2 * blob_sigma * blob_sigma)));
      }
    const FeatureSet f = ExtractSift(View(img), SiftOptions{});
    double sx = 0, sy = 0;
    int found = 0;
    for (const auto& c : centres) {
      double best = 1.5;
      const Keypoint* nearest = nullptr;
      for (const auto& k : f.keypoints)
        if (const double d = std::hypot(k.x - c.x, k.y - c.y); d < best) {
          best = d;
          nearest = &k;
        }
      if (!nearest) continue;
      sx += nearest->x - c.x;
      sy += nearest->y - c.y;
      ++found;
    }
    ASSERT_GE(found, 90) << "blob sigma " << blob_sigma;
    EXPECT_NEAR(sx / found, 0.0, 0.03) << "blob sigma " << blob_sigma;
    EXPECT_NEAR(sy / found, 0.0, 0.03) << "blob sigma " << blob_sigma;
  }
}

TEST(Features, TiledExtractionAgreesWithWholeImage) {
  const cv::Mat a = testing::MakeTexture(1100, 800, 2);
  SiftOptions whole;
  whole.max_features = 0;
  whole.tile_size = 4096;
  SiftOptions tiled = whole;
  tiled.tile_size = 512;
  tiled.tile_overlap = 96;
  const FeatureSet fw = ExtractSift(View(a), whole), ft = ExtractSift(View(a), tiled);
  ASSERT_GT(fw.size(), 2000u);
  // Same features (position, size, descriptor) for all but a few near tile seams.
  // Exact up to size tile_overlap / 5.3 (header); larger ones are approximate.
  size_t same = 0, small = 0, small_same = 0;
  for (size_t i = 0; i < ft.size(); ++i) {
    const auto& p = ft.keypoints[i];
    const bool is_small = p.scale <= tiled.tile_overlap / 5.3f;
    small += is_small;
    for (size_t j = 0; j < fw.size(); ++j) {
      const auto& q = fw.keypoints[j];
      if (std::abs(p.x - q.x) < 0.05f && std::abs(p.y - q.y) < 0.05f &&
          std::abs(p.scale - q.scale) < 0.05f &&
          SquaredDistance(ft.Descriptor(i), fw.Descriptor(j)) < 20 * 20) {
        ++same;
        small_same += is_small;
        break;
      }
    }
  }
  EXPECT_GT(static_cast<double>(same) / ft.size(), 0.9) << same << " of " << ft.size();
  EXPECT_GT(static_cast<double>(small_same) / small, 0.97) << small_same << " of " << small;
  EXPECT_NEAR(static_cast<double>(ft.size()) / fw.size(), 1.0, 0.1);
  // No duplicates from the overlaps.
  for (size_t i = 1; i < ft.size(); ++i) {
    const auto& p = ft.keypoints[i - 1];
    const auto& q = ft.keypoints[i];
    EXPECT_FALSE(p.x == q.x && p.y == q.y && p.scale == q.scale && p.orientation == q.orientation);
  }
}

TEST(Features, CapsAndScaleFilter) {
  const cv::Mat a = testing::MakeTexture(900, 700, 3);
  SiftOptions o;
  o.tile_size = 400;
  o.tile_overlap = 64;
  o.max_features = 500;
  const FeatureSet f = ExtractSift(View(a), o);
  EXPECT_EQ(f.size(), 500u);
  // Per-tile caps spread the features: every quarter of the image holds some.
  int quarter[4] = {0, 0, 0, 0};
  for (const auto& k : f.keypoints) ++quarter[(k.x > 450) + 2 * (k.y > 350)];
  for (int q : quarter) EXPECT_GT(q, 60);
  o.max_features = 0;
  o.min_scale_px = 4;
  o.max_scale_px = 10;
  for (const auto& k : ExtractSift(View(a), o).keypoints) {
    EXPECT_GE(k.scale, 4);
    EXPECT_LE(k.scale, 10);
  }
  o.tile_overlap = -1;
  EXPECT_FALSE(o.Check().empty());
  EXPECT_THROW(ExtractSift(View(a), o), InputError);
}

TEST(Features, GdalTilesEqualInMemoryTiles) {
  const auto dir = TempDir("gdal");
  const cv::Mat a = testing::MakeTexture(1000, 700, 4);
  cv::Mat rgb;
  cv::cvtColor(a, rgb, cv::COLOR_GRAY2BGR);
  ASSERT_TRUE(cv::imwrite((dir / "grey.tif").string(), a));
  ASSERT_TRUE(cv::imwrite((dir / "rgb.tif").string(), rgb));
  SiftOptions o;
  o.tile_size = 500;
  o.tile_overlap = 64;
  const FeatureSet mem = ExtractSift(View(a), o);
  int w = 0, h = 0;
  const FeatureSet grey = ExtractSiftFromFile(dir / "grey.tif", o, Progress::Null(), &w, &h);
  EXPECT_EQ(w, 1000);
  EXPECT_EQ(h, 700);
  EXPECT_EQ(grey.descriptors, mem.descriptors);
  const FeatureSet colour = ExtractSiftFromFile(dir / "rgb.tif", o);
  EXPECT_EQ(colour.size(), mem.size());  // equal grey levels -> same grey image
  EXPECT_THROW(ExtractSiftFromFile(dir / "missing.tif", o), InputError);
}

// Same keypoints (bit for bit, in the same order) and descriptors.
void ExpectSameFeatures(const FeatureSet& a, const FeatureSet& b) {
  EXPECT_EQ(a.descriptors, b.descriptors);
  ASSERT_EQ(a.keypoints.size(), b.keypoints.size());
  for (size_t i = 0; i < a.keypoints.size(); ++i) {
    EXPECT_EQ(a.keypoints[i].x, b.keypoints[i].x);
    EXPECT_EQ(a.keypoints[i].y, b.keypoints[i].y);
    EXPECT_EQ(a.keypoints[i].scale, b.keypoints[i].scale);
    EXPECT_EQ(a.keypoints[i].orientation, b.keypoints[i].orientation);
  }
}

// Tiles in parallel: the same features, in the same order, as one thread (the in-memory path
// and the file path, several tiles per image and several images).
TEST(Features, TileParallelOutputEqualsSequential) {
  const auto dir = TempDir("parallel");
  const cv::Mat a = testing::MakeTexture(1300, 900, 21), b = testing::MakeTexture(700, 500, 22);
  ASSERT_TRUE(cv::imwrite((dir / "a.tif").string(), a));
  ASSERT_TRUE(cv::imwrite((dir / "b.tif").string(), b));
  SiftOptions seq;
  seq.tile_size = 480;
  seq.tile_overlap = 64;
  seq.max_features = 2500;  // the per-tile caps bite
  seq.num_threads = 1;
  SiftOptions par = seq;
  par.num_threads = 3;
  const FeatureSet ms = ExtractSift(View(a), seq);
  ASSERT_GT(ms.size(), 1000u);
  ExpectSameFeatures(ms, ExtractSift(View(a), par));
  const std::vector<ImageToExtract> images = {{"a", dir / "a.tif"}, {"b", dir / "b.tif"}};
  auto from_files = [&images](const SiftOptions& o) {
    std::vector<FeatureSet> out;
    ExtractSiftFiles(images, o, Progress::Null(), [&out](size_t i, ExtractedImage&& e) {
      EXPECT_EQ(i, out.size());  // input order
      out.push_back(std::move(e.features));
    });
    return out;
  };
  const auto files_seq = from_files(seq), files_par = from_files(par);
  ASSERT_EQ(files_seq.size(), 2u);
  ASSERT_EQ(files_par.size(), 2u);
  ExpectSameFeatures(files_seq[0], ms);  // the grey file is the in-memory image
  ExpectSameFeatures(files_seq[0], files_par[0]);
  ExpectSameFeatures(files_seq[1], files_par[1]);
}

// The grey levels read from RGB and 16-bit files, pixel for pixel, against the conversion
// computed here exactly (long double): Rec. 601 weights, 16-bit bands scaled from their
// min..max to 0..255, rounded to the nearest level.
TEST(Features, GreyReadMatchesExactConversion) {
  const auto dir = TempDir("grey");
  const int w = 300, h = 200;
  std::vector<cv::Mat> channels;  // R, G, B
  for (unsigned seed : {31u, 32u, 33u}) channels.push_back(testing::MakeTexture(w, h, seed));
  // Full range in every band (so the 16-bit scaling below is exactly known).
  for (auto& c : channels) {
    c.at<uint8_t>(0, 0) = 0;
    c.at<uint8_t>(0, 1) = 255;
  }
  cv::Mat bgr8, bgr16, grey16;
  cv::merge(std::vector<cv::Mat>{channels[2], channels[1], channels[0]}, bgr8);
  bgr8.convertTo(bgr16, CV_16U, 200.0, 1000.0);  // 1000 .. 52000
  channels[0].convertTo(grey16, CV_16U, 100.0, 7.0);
  ASSERT_TRUE(cv::imwrite((dir / "rgb8.tif").string(), bgr8));
  ASSERT_TRUE(cv::imwrite((dir / "rgb16.tif").string(), bgr16));
  ASSERT_TRUE(cv::imwrite((dir / "grey16.tif").string(), grey16));
  const long double wt[3] = {0.299L, 0.587L, 0.114L};
  auto check = [&](const std::string& file, int x0, int y0, int ww, int hh, auto exact) {
    const std::vector<uint8_t> g = ReadGray(dir / file, x0, y0, ww, hh);
    ASSERT_EQ(g.size(), static_cast<size_t>(ww) * hh) << file;
    int bad = 0;
    for (int y = 0; y < hh; ++y)
      for (int x = 0; x < ww; ++x) {
        const long double e = exact(x0 + x, y0 + y);
        bad += std::abs(g[y * ww + x] - e) > 0.5L + 1e-9L;
      }
    EXPECT_EQ(bad, 0) << file;
  };
  auto rgb = [&](int x, int y) {
    long double s = 0;
    for (int b = 0; b < 3; ++b) s += wt[b] * channels[b].at<uint8_t>(y, x);
    return s;
  };
  check("rgb8.tif", 0, 0, w, h, rgb);
  check("rgb8.tif", 37, 21, 101, 77, rgb);  // a window
  check("rgb16.tif", 0, 0, w, h, rgb);      // (200 v + 1000 - 1000) * 255 / (200 * 255) = v
  check("grey16.tif", 5, 9, 200, 150,
        [&](int x, int y) { return static_cast<long double>(channels[0].at<uint8_t>(y, x)); });
  EXPECT_THROW(ReadGray(dir / "rgb8.tif", 250, 0, 100, 10), InputError);
  EXPECT_THROW(ReadGray(dir / "missing.tif", 0, 0, 10, 10), InputError);
}

TEST(Features, StageIsIncrementalAndCancellable) {
  const auto dir = TempDir("stage");
  std::vector<ImageToExtract> images;
  for (int i = 0; i < 3; ++i) {
    const std::string name = "img" + std::to_string(i) + ".tif";
    ASSERT_TRUE(cv::imwrite((dir / name).string(), testing::MakeTexture(300, 200, 10 + i)));
    images.push_back({name, dir / name});
  }
  Workspace ws(dir / "workspace" / "aerotri.db");
  SiftOptions o;
  o.num_threads = 2;
  {
    Progress cancelled;
    cancelled.RequestCancel();
    EXPECT_THROW(pipeline::ExtractFeatures(images, ws, o, cancelled), Cancelled);
    EXPECT_TRUE(ws.ImageNames().empty());  // rolled back
  }
  const auto s1 = pipeline::ExtractFeatures(images, ws, o, Progress::Null());
  EXPECT_EQ(s1.extracted, 3u);
  EXPECT_EQ(s1.skipped, 0u);
  EXPECT_GT(ws.FeatureCount("img1.tif"), 100u);
  const auto s2 = pipeline::ExtractFeatures(images, ws, o, Progress::Null());
  EXPECT_EQ(s2.extracted, 0u);
  EXPECT_EQ(s2.skipped, 3u);
  o.contrast_threshold = 0.03;  // new settings -> re-extract
  EXPECT_EQ(pipeline::ExtractFeatures(images, ws, o, Progress::Null()).extracted, 3u);
  images.push_back({"bad.tif", dir / "bad.tif"});
  EXPECT_THROW(pipeline::ExtractFeatures(images, ws, o, Progress::Null()), InputError);
}

}  // namespace
}  // namespace aerotri
