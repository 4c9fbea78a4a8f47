// Workspace database: round trips, incremental settings hash, rollback on a failed stage.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <thread>

#include "core/store/workspace.h"
#include "core/util/error.h"

namespace aerotri {
namespace {

std::filesystem::path TempDb(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("aerotri_store_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return Workspace::PathForProject(dir / "project.json");
}

FeatureSet RandomFeatures(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1000);
  std::uniform_int_distribution<int> b(0, 255);
  FeatureSet f;
  for (size_t i = 0; i < n; ++i) {
    uint8_t d[kDescriptorDim];
    for (auto& v : d) v = static_cast<uint8_t>(b(rng));
    f.Add({u(rng), u(rng), u(rng) / 100, u(rng) * 0.36f}, d);
  }
  return f;
}

TEST(Store, PathForProject) {
  EXPECT_EQ(Workspace::PathForProject("/a/b/project.json"),
            std::filesystem::path("/a/b/workspace/aerotri.db"));
}

TEST(Store, FeaturesRoundTripAndSettingsHash) {
  const auto db = TempDb("features");
  const FeatureSet f = RandomFeatures(1000, 1);
  {
    Workspace ws(db);
    EXPECT_FALSE(ws.HasFeatures("a.tif", "h1"));
    ws.WriteFeatures("a.tif", 640, 480, "h1", f);
    ws.WriteFeatures("b.tif", 640, 480, "h1", FeatureSet{});
  }
  Workspace ws(db);  // reopen: persisted
  EXPECT_TRUE(ws.HasFeatures("a.tif", "h1"));
  EXPECT_FALSE(ws.HasFeatures("a.tif", "h2"));
  EXPECT_EQ(ws.FeatureCount("a.tif"), 1000u);
  EXPECT_EQ(ws.FeatureCount("b.tif"), 0u);
  const FeatureSet g = ws.ReadFeatures("a.tif");
  ASSERT_EQ(g.size(), f.size());
  EXPECT_EQ(g.descriptors, f.descriptors);
  for (size_t i = 0; i < f.size(); ++i) {
    EXPECT_EQ(g.keypoints[i].x, f.keypoints[i].x);
    EXPECT_EQ(g.keypoints[i].orientation, f.keypoints[i].orientation);
  }
  EXPECT_EQ(ws.ReadFeatures("b.tif").size(), 0u);
  EXPECT_THROW(ws.ReadFeatures("missing.tif"), InputError);
  EXPECT_EQ(ws.ImageNames(), (std::vector<std::string>{"a.tif", "b.tif"}));
}

TEST(Store, MatchesRoundTripAndInvalidation) {
  Workspace ws(TempDb("matches"));
  ws.WriteFeatures("a", 10, 10, "h", RandomFeatures(10, 2));
  ws.WriteFeatures("b", 10, 10, "h", RandomFeatures(10, 3));
  PairMatches m;
  m.image1 = "a";
  m.image2 = "b";
  m.method = "dem";
  m.matches = {{1, 2}, {3, 4}, {9, 0}};
  m.verified = true;
  m.fundamental = std::array<double, 9>{1, 2, 3, 4, 5, 6, 7, 8, 9};
  ws.WriteMatches(m);
  const auto r = ws.ReadMatches("a", "b", "dem");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->matches.size(), 3u);
  EXPECT_EQ(r->matches[2].index1, 9u);
  EXPECT_TRUE(r->verified);
  ASSERT_TRUE(r->fundamental);
  EXPECT_EQ((*r->fundamental)[8], 9);
  EXPECT_FALSE(ws.ReadMatches("a", "b", "flann"));
  EXPECT_EQ(ws.ReadAllMatches("dem").size(), 1u);
  // Re-extracting image b invalidates the matches that referenced its keypoint indices.
  ws.WriteFeatures("b", 10, 10, "h2", RandomFeatures(5, 4));
  EXPECT_FALSE(ws.ReadMatches("a", "b", "dem"));
  m.image2 = "unknown";
  EXPECT_THROW(ws.WriteMatches(m), InputError);
}

TEST(Store, TransactionRollsBackOnException) {
  Workspace ws(TempDb("tx"));
  ws.WriteFeatures("a", 10, 10, "old", RandomFeatures(3, 5));
  try {
    Workspace::Transaction tx(ws);
    ws.WriteFeatures("a", 10, 10, "new", RandomFeatures(7, 6));
    ws.WriteFeatures("c", 10, 10, "new", RandomFeatures(7, 6));
    EXPECT_EQ(ws.FeatureCount("a"), 7u);  // visible inside the transaction
    throw Cancelled();
  } catch (const Cancelled&) {
  }
  EXPECT_TRUE(ws.HasFeatures("a", "old"));
  EXPECT_EQ(ws.FeatureCount("a"), 3u);
  EXPECT_FALSE(ws.FindImage("c"));
  {
    Workspace::Transaction tx(ws);
    ws.WriteFeatures("c", 10, 10, "new", RandomFeatures(2, 7));
    tx.Commit();
  }
  EXPECT_EQ(ws.FeatureCount("c"), 2u);
}

TEST(Store, ConcurrentWritersInsideOneTransaction) {
  Workspace ws(TempDb("threads"));
  Workspace::Transaction tx(ws);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&ws, t] {
      for (int i = 0; i < 10; ++i)
        ws.WriteFeatures("img" + std::to_string(t * 10 + i), 10, 10, "h", RandomFeatures(20, t));
    });
  for (auto& th : threads) th.join();
  tx.Commit();
  EXPECT_EQ(ws.ImageNames().size(), 40u);
  EXPECT_EQ(ws.FeatureCount("img37"), 20u);
}

TEST(Store, TracksAndRuns) {
  Workspace ws(TempDb("tracks"));
  ws.EnsureImage("a", 1, 1);
  ws.EnsureImage("b", 1, 1);
  ws.WriteTracks({{{"a", 1}, {"b", 2}}, {{"b", 5}}});
  const auto t = ws.ReadTracks();
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0][1].first, "b");
  EXPECT_EQ(t[1][0].second, 5u);
  ws.AddRun("matching", "{\"x\":1}");
  ASSERT_EQ(ws.Runs().size(), 1u);
  EXPECT_EQ(ws.Runs()[0].json, "{\"x\":1}");
}

TEST(Store, PipelineRunsWithBlobsAndViewSelections) {
  const auto db = TempDb("pipeline_runs");
  Workspace ws(db);
  EXPECT_TRUE(ws.PipelineRuns().empty());
  EXPECT_FALSE(ws.ReadPipelineRun(1));
  PipelineRunRecord r;
  r.label = "first";
  r.settings_json = "{\"run\":{}}";
  r.report_json = "{\"images\":3}";
  r.info_json = "{}";
  // Binary data with zero bytes and an empty blob survive unchanged.
  std::string bytes(1000, '\0');
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7);
  r.data = {{"points", bytes}, {"empty", ""}};
  const int64_t a = ws.AddPipelineRun(r);
  r.label = "second";
  const int64_t b = ws.AddPipelineRun(r);
  EXPECT_GT(b, a);
  const auto list = ws.PipelineRuns();
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].label, "first");
  EXPECT_TRUE(list[0].data.empty());  // the list does not carry the blobs
  EXPECT_FALSE(list[0].created.empty());
  const auto back = ws.ReadPipelineRun(a);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->report_json, "{\"images\":3}");
  ASSERT_EQ(back->data.size(), 2u);
  EXPECT_EQ(back->data[0].first, "empty");  // by name
  EXPECT_EQ(back->data[0].second, "");
  EXPECT_EQ(back->data[1].second, bytes);
  // Deleting a run deletes its blobs (and ids are not reused).
  ws.DeletePipelineRun(a);
  EXPECT_FALSE(ws.ReadPipelineRun(a));
  ws.DeletePipelineRun(b);
  EXPECT_GT(ws.AddPipelineRun(r), b);

  EXPECT_FALSE(ws.ReadViewSelection("plane"));
  ws.WriteViewSelection("plane", "{\"n\":1}");
  ws.WriteViewSelection("dem", "{\"n\":2}");
  ws.WriteViewSelection("plane", "{\"n\":3}");
  ASSERT_TRUE(ws.ReadViewSelection("plane"));
  EXPECT_EQ(ws.ReadViewSelection("plane")->json, "{\"n\":3}");
  EXPECT_EQ(ws.ReadViewSelection("dem")->json, "{\"n\":2}");
  // A rolled-back transaction leaves neither a run nor a selection behind.
  {
    Workspace::Transaction tx(ws);
    ws.AddPipelineRun(r);
    ws.WriteViewSelection("dem", "{\"n\":4}");
  }
  EXPECT_EQ(ws.PipelineRuns().size(), 1u);
  EXPECT_EQ(ws.ReadViewSelection("dem")->json, "{\"n\":2}");
  // Another connection reads the same.
  Workspace other(db);
  EXPECT_EQ(other.PipelineRuns().size(), 1u);
}

TEST(Store, CorruptFileIsInputError) {
  const auto db = TempDb("corrupt");
  std::filesystem::create_directories(db.parent_path());
  {
    std::FILE* f = std::fopen(db.c_str(), "wb");
    std::fputs("this is not a database, just text that is long enough to matter...........", f);
    std::fclose(f);
  }
  EXPECT_THROW(Workspace ws(db), InputError);
}

}  // namespace
}  // namespace aerotri
