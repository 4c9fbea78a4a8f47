#pragma once
// A finished run on a small synthetic block for the run-store and export tests: the "demo"
// survey of core/synth without rendered images (poses, control, DEM, truth), adjusted with the
// test-only correspondences projected from the truth (0.3 px noise). Built once per test
// process (about two seconds).

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include "core/pipeline/run.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/synth/survey.h"

namespace aerotri::test {

struct DemoRun {
  // The shared run lives until the test process exits; its directory goes with it.
  ~DemoRun() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  std::filesystem::path dir;
  Project project;
  pipeline::RunOptions options;
  pipeline::RunResult result;
};

inline const DemoRun& SharedDemoRun() {
  static const std::unique_ptr<DemoRun> run = [] {
    auto r = std::make_unique<DemoRun>();
    r->dir =
        std::filesystem::temp_directory_path() / ("aerotri_demo_run_" + std::to_string(::getpid()));
    std::filesystem::remove_all(r->dir);
    synth::SurveyOptions so = synth::SurveyPreset("demo");
    so.render_images = false;
    synth::GenerateSurvey(so, r->dir, Progress::Null());
    r->project = LoadProject(r->dir / "project.json");
    r->options.correspondences_from_truth = true;
    r->options.scene = pipeline::SceneKind::kPlane;  // the stored-run tests expect a plane run
    r->options.truth_correspondences.noise_px = 0.3;
    r->options.triangulation.tie_sigma_px = 0.3;
    // A scratch workspace: the run writes its stage log there; the tests use their own.
    Workspace ws(r->dir / "scratch.db");
    r->result = pipeline::RunPipeline(r->project, ws, r->options, Progress::Null());
    return r;
  }();
  return *run;
}

inline std::filesystem::path TempWorkspace(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("aerotri_runstore_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir / "workspace" / "aerotri.db";
}

}  // namespace aerotri::test
