#pragma once
// Shared by the fuzz harnesses: the input as a file (the importers read files) and the rule
// for exceptions.
//
// Rule: bad input must end in an InputError (the CLI's exit 1 with file, line and item). Any
// other exception escapes LLVMFuzzerTestOneInput, terminates the process and is a finding, like
// a crash, a sanitizer report, a hang (-timeout) or a leak.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/project/project.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::fuzz {

// A folder of this process (in /dev/shm when present: no disk writes), removed at exit.
inline const std::filesystem::path& ScratchDir() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path base =
        fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    fs::path d = base / ("aerotri-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(ScratchDir(), ec);
    });
    return d;
  }();
  return dir;
}

// Writes the input to ScratchDir()/name (overwriting) and returns the path.
inline std::filesystem::path WriteInput(const uint8_t* data, size_t size, const std::string& name) {
  const std::filesystem::path p = ScratchDir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

// Silences the log (warnings about bad rows are expected by the thousand).
inline void QuietLog() {
  SetLogSink([](LogLevel, const std::string&) {});
}

// Runs f; an InputError is the expected answer to bad input.
template <typename F>
void ExpectInputError(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

// A project for the importers to fill: UTM 32N, one 4000 x 3000 sensor, images IMG_0001.JPG
// to IMG_0004.JPG (pose rows and GCP observations name them), control point "P1" (duplicate ids).
inline Project SmallProject() {
  Project p;
  p.crs = "EPSG:32632";
  p.sensors.push_back({"cam", Intrinsics::Ideal(4000, 3000, 3000.0)});
  for (int i = 1; i <= 4; ++i) {
    Image im;
    im.name = "IMG_000" + std::to_string(i) + ".JPG";
    im.path = im.name;
    im.sensor = "cam";
    p.images.push_back(im);
  }
  ControlPoint cp;
  cp.id = "P1";
  cp.xyz = {650000.0, 5200000.0, 500.0};
  p.control_points.push_back(cp);
  return p;
}

}  // namespace aerotri::fuzz
