// A FLANN index depends only on its descriptors (issue 15, determinism): the randomized
// kd-tree and k-means builds draw random numbers, and before the fix they drew from the
// building thread's cv::theRNG() (whose state depends on what the thread built before) and
// from std::rand(), so which worker built an image's index changed the matches.

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <random>
#include <thread>
#include <vector>

#include "core/matching/descriptor_search.h"
#include "core/matching/flann.h"

using namespace aerotri;
using namespace aerotri::matching;

namespace {

FeatureSet RandomFeatures(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  FeatureSet f;
  std::vector<uint8_t> d(kDescriptorDim);
  for (size_t i = 0; i < n; ++i) {
    for (auto& v : d) v = static_cast<uint8_t>(byte(rng));
    f.Add({float(i), 0.f, 1.f, 0.f}, d.data());
  }
  return f;
}

struct Result {
  std::vector<int> best, best_sq, second_sq;
  friend bool operator==(const Result&, const Result&) = default;
};

Result Search(const FlannIndex& index, const FeatureSet& queries) {
  std::vector<NearestTwo> out;
  std::vector<uint32_t> best_index;
  index.Search2(queries, &out, &best_index);
  Result r;
  for (const NearestTwo& n : out) {
    r.best.push_back(n.best);
    r.best_sq.push_back(n.best_sq);
    r.second_sq.push_back(n.second_sq);
  }
  return r;
}

// Random 128-D descriptors: the approximate search (128 checks) misses some true neighbours,
// and which ones depends on the random trees, so different trees give different results.
TEST(FlannDeterminism, IndexDoesNotDependOnTheThreadOrWhatItBuiltBefore) {
  const FeatureSet data = RandomFeatures(3000, 1), queries = RandomFeatures(400, 2);
  for (MatcherKind kind : {MatcherKind::kFlannKdTree, MatcherKind::kFlannKMeans}) {
    const FlannOptions o;
    const Result first = Search(FlannIndex(data, kind, o), queries);
    // Same thread, after other builds and other draws from the thread's RNG.
    const FlannIndex other(RandomFeatures(500, 3), kind, o);
    cv::theRNG().next();
    const Result again = Search(FlannIndex(data, kind, o), queries);
    // Another thread (its own cv::theRNG()).
    Result in_thread;
    std::thread([&] { in_thread = Search(FlannIndex(data, kind, o), queries); }).join();
    EXPECT_TRUE(first == again) << MatcherName(kind);
    EXPECT_TRUE(first == in_thread) << MatcherName(kind);
  }
}

}  // namespace
