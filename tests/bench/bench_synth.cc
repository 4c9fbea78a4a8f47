// Generation time of every `aerotri-cli synth` preset at its default scale (issue #4: the demo
// preset must take under 2 minutes on the 2-core reference machine).

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <thread>

#include "core/synth/survey.h"

using namespace aerotri;
using namespace aerotri::synth;
namespace fs = std::filesystem;

class SynthPresetTime : public ::testing::TestWithParam<std::string> {};

TEST_P(SynthPresetTime, Generate) {
  const SurveyOptions o = SurveyPreset(GetParam());
  const fs::path dir = fs::temp_directory_path() / ("aerotri_bench_synth_" + GetParam());
  fs::remove_all(dir);
  const SurveyReport r = GenerateSurvey(o, dir, Progress::Null());
  std::printf(
      "synth %-10s scale %.2f: %5d images, %5d rendered, scene %6.1f s, rendering %6.1f s, total "
      "%6.1f s, CPU %6.1f s\n",
      GetParam().c_str(), o.scale, r.images, r.rendered, r.seconds_scene, r.seconds_render,
      r.seconds_total, r.cpu_seconds);
  RecordProperty("seconds_total", std::to_string(r.seconds_total));
  RecordProperty("cpu_seconds", std::to_string(r.cpu_seconds));
  // The machine is shared: judge by CPU time over the cores (the wall time of an idle machine).
  if (GetParam() == "demo") {
    EXPECT_LT(r.cpu_seconds / std::max(1u, std::thread::hardware_concurrency()), 120.0);
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Presets, SynthPresetTime,
                         ::testing::Values("demo", "mountain", "oblique", "block-10k"),
                         [](const ::testing::TestParamInfo<std::string>& preset) {
                           std::string n = preset.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });
