#include <gtest/gtest.h>

#include <algorithm>
#include <thread>
#include <vector>

#include "core/util/error.h"
#include "core/util/progress.h"
#include "core/util/strings.h"

using namespace aerotri;

TEST(Strings, StrictNumberParsing) {
  EXPECT_EQ(ParseFiniteDouble(" 12.5 "), 12.5);
  EXPECT_EQ(ParseFiniteDouble("-3e2"), -300.0);
  EXPECT_EQ(ParseFiniteDouble("+4"), 4.0);
  EXPECT_FALSE(ParseFiniteDouble("nan"));
  EXPECT_FALSE(ParseFiniteDouble("inf"));
  EXPECT_FALSE(ParseFiniteDouble(""));
  EXPECT_FALSE(ParseFiniteDouble("1.2x"));
  EXPECT_TRUE(ParseDouble("nan").has_value());
  EXPECT_EQ(ParseInt("42"), 42);
  EXPECT_FALSE(ParseInt("4.2"));
}

TEST(Strings, Split) {
  EXPECT_EQ(Split("a,,b", ","), (std::vector<std::string>{"a", "", "b"}));
  EXPECT_EQ(SplitWhitespace("  a \t b  "), (std::vector<std::string>{"a", "b"}));
}

TEST(Error, LocationNamesFileLineItem) {
  InputError e(Location{"poses.csv", 7, "column 'x'"}, "not a number");
  EXPECT_STREQ(e.what(), "poses.csv:7: column 'x': not a number");
}

TEST(Progress, SubRangesMapIntoParent) {
  std::vector<double> seen;
  CallbackProgress root([&](double f, const std::string&) { seen.push_back(f); });
  auto sub = root.Sub(0.5, 1.0, "stage");
  sub->Report(0.5, "half");
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_DOUBLE_EQ(seen[0], 0.75);
  EXPECT_DOUBLE_EQ(root.fraction(), 0.75);
}

TEST(Progress, PrefixesJoinWithOneColon) {
  std::string last;
  CallbackProgress root([&](double, const std::string& m) { last = m; });
  auto a = root.Sub(0.0, 1.0, "survey: ");
  auto b = a->Sub(0.0, 1.0, "image s01");
  b->Report(0.5, "rendering");
  EXPECT_EQ(last, "survey: image s01: rendering");
}

TEST(Progress, CancelReachesChildrenAndThreads) {
  Progress root;
  auto sub = root.Sub(0.0, 0.5);
  EXPECT_FALSE(sub->IsCancelled());
  std::thread t([&] { root.RequestCancel(); });
  t.join();
  EXPECT_TRUE(sub->IsCancelled());
  EXPECT_THROW(sub->ThrowIfCancelled(), Cancelled);
}

TEST(Progress, CounterCountsFromManyThreads) {
  double last = 0;
  CallbackProgress root([&](double f, const std::string&) { last = std::max(last, f); });
  ProgressCounter counter(root, 1000, "work");
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < 250; ++i) counter.Tick();
    });
  for (auto& t : threads) t.join();
  EXPECT_DOUBLE_EQ(last, 1.0);
}
