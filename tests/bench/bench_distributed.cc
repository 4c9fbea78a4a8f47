// Issue 19 benchmark: features + matching over MPI ranks. The demo preset (scale from
// AEROTRI_BENCH_DISTRIBUTED_SCALE, default 0.1) is generated once; then, each on a fresh copy
// without a workspace, `aerotri-cli run --until matching` in one process and `mpirun -np N
// aerotri-cli run --distributed --until matching` for N = 1, 2, 4 (--oversubscribe: the
// reference machine has 2 cores, so about 2x is the best to expect). Prints per run the wall
// time of the features and matching stages (the CLI's own timings), the bytes rank 0 received
// per image for features and sent per image for matching (rank 0's log), and checks that every
// run stored the same number of verified correspondences.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include "core/synth/survey.h"
#include "core/util/progress.h"
#include "tests/support/run_cli.h"
#include "tests/support/temp_files.h"

using namespace aerotri;
namespace fs = std::filesystem;

namespace {

using Output = test::CliOutput;
using test::RunShell;

std::string Find(const std::string& text, const std::string& pattern) {
  std::smatch m;
  return std::regex_search(text, m, std::regex(pattern)) ? m[1].str() : "-";
}

TEST(BenchDistributed, FeaturesAndMatchingOverRanks) {
  const char* scale_env = std::getenv("AEROTRI_BENCH_DISTRIBUTED_SCALE");
  const double scale = scale_env ? std::atof(scale_env) : 0.1;
  const fs::path survey = test::FreshTempDir("aerotri_bench_distributed_survey");
  synth::SurveyOptions so = synth::SurveyPreset("demo");
  so.scale = scale;
  const synth::SurveyReport sr = synth::GenerateSurvey(so, survey, Progress::Null());
  std::printf("demo survey at scale %.2f: %d images\n", scale, sr.images);
  std::string verified;
  for (int ranks : {0, 1, 2, 4}) {  // 0: one process without MPI
    const fs::path dir = test::FreshTempDir("aerotri_bench_distributed_" + std::to_string(ranks));
    fs::remove_all(dir);
    fs::copy(survey, dir, fs::copy_options::recursive);
    fs::remove_all(dir / "workspace");
    const std::string args = "run " + (dir / "project.json").string() + " --until matching";
    const std::string cmd = ranks == 0
                                ? std::string(AEROTRI_CLI) + " " + args
                                : std::string(AEROTRI_MPIEXEC) + " -np " + std::to_string(ranks) +
                                      " --oversubscribe --allow-run-as-root " + AEROTRI_CLI + " " +
                                      args + " --distributed";
    const Output r = RunShell(cmd);
    ASSERT_EQ(r.status, 0) << r.out;
    const std::string features = Find(r.out, "features ([0-9.]+) s");
    const std::string matching = Find(r.out, "matching ([0-9.]+) s");
    const std::string v = Find(r.out, "([0-9]+) verified correspondences");
    std::printf(
        "%-12s features %6s s, matching %6s s, %s verified; features received %s kB/image, "
        "matching sent %s kB/image\n",
        ranks == 0 ? "1 process" : (std::to_string(ranks) + " ranks").c_str(), features.c_str(),
        matching.c_str(), v.c_str(),
        Find(r.out, "features of [^\n]*received [^\n]*\\(([0-9]+) kB").c_str(),
        Find(r.out, "pairs over [^\n]*sent [^(]*\\(([0-9]+) kB").c_str());
    RecordProperty("features_s_" + std::to_string(ranks), features);
    RecordProperty("matching_s_" + std::to_string(ranks), matching);
    if (verified.empty()) verified = v;
    EXPECT_EQ(v, verified) << "the runs differ";
    fs::remove_all(dir);
  }
  fs::remove_all(survey);
}

}  // namespace
