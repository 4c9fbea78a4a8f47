// BuildTracks depends only on the set of match pairs, not on the order they come in (issue 15,
// determinism): the workspace returns pairs in image-id order, and image ids follow the order
// images were first written, so a greedy conflict split in input order made the tracks, and
// through them every reported number, depend on thread timing in the features stage.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "core/sfm/tracks.h"

using namespace aerotri::sfm;

namespace {

std::vector<std::vector<FeatureRef>> Features(const std::vector<Track>& tracks) {
  std::vector<std::vector<FeatureRef>> out;
  for (const Track& t : tracks) out.push_back(t.features);
  return out;
}

// A conflicting component: 0/0 - 1/0 - 2/0 and 0/0 - 2/1 (two features of image 2). The greedy
// split keeps whichever chain it meets first.
TEST(TrackOrder, ConflictSplitDoesNotDependOnPairOrder) {
  const PairMatches p01{0, 1, {{0, 0}}}, p12{1, 2, {{0, 0}}}, p02{0, 2, {{0, 1}}};
  TrackStats sa, sb;
  const auto a = BuildTracks({p01, p02, p12}, TrackOptions{}, &sa);
  const auto b = BuildTracks({p12, p01, p02}, TrackOptions{}, &sb);
  EXPECT_EQ(sa.conflicting, 1u);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(Features(a), Features(b));
  // Processed by image pair: (0,1), then (0,2) takes 2/1, (1,2) is refused.
  EXPECT_EQ(a[0].features, (std::vector<FeatureRef>{{0, 0}, {1, 0}, {2, 1}}));
}

// Many random graphs with conflicts, each in 5 random pair orders: identical tracks and stats.
TEST(TrackOrder, RandomGraphsGiveTheSameTracksInAnyPairOrder) {
  std::mt19937 rng(7);
  for (int graph = 0; graph < 20; ++graph) {
    const int images = 6, features = 15;
    std::vector<PairMatches> pairs;
    std::uniform_int_distribution<int> f(0, features - 1);
    for (int i = 0; i < images; ++i)
      for (int j = i + 1; j < images; ++j) {
        PairMatches pm{i, j, {}};
        for (int m = 0; m < 12; ++m) pm.matches.push_back({f(rng), f(rng)});
        pairs.push_back(pm);
      }
    TrackStats s0;
    const auto t0 = BuildTracks(pairs, TrackOptions{}, &s0);
    EXPECT_GT(s0.conflicting, 0u);
    for (int k = 0; k < 5; ++k) {
      std::vector<PairMatches> shuffled = pairs;
      std::shuffle(shuffled.begin(), shuffled.end(), rng);
      TrackStats s;
      const auto t = BuildTracks(shuffled, TrackOptions{}, &s);
      EXPECT_EQ(Features(t), Features(t0)) << "graph " << graph << ", order " << k;
      EXPECT_EQ(s.split_tracks, s0.split_tracks);
      EXPECT_EQ(s.components, s0.components);
    }
  }
}

}  // namespace
