#pragma once
// truth.json, the ground truth of a synthetic survey (DESIGN.md §4), as one schema: the
// generator (core/synth) writes it through WriteTruthFile, the pipeline (core/pipeline/truth.h
// LoadTruth) and the tests read it through ReadTruthFile.
//
// The file is in the project CRS with the cameras.csv conventions (camera centre x y z, omega
// phi kappa in degrees, DESIGN.md §5):
//   {"format":"aerotri-truth", "version":1, "preset", "seed", "scale", "crs", "gsd_m",
//    "flying_height_m",
//    "cameras":[{"name","x","y","z","omega","phi","kappa", "time","group","strip","flight",
//                "sweep_deg","antenna":[x,y,z],"roll","pitch","heading"}],
//    "points":[{"id","type":"gcp"|"cp","x","y","z","observations":[{"image","x","y"}]}],
//    "mounting":{"lever_arm_gps_ins","lever_arm_ins_cam","boresight_deg"(,"gps_bias")},
//    "gps_bias_m":[..], "gps_drift_mps":[..], "gps_t0",
//    "gps_flights":[{"flight","strips":[..],"bias_m":[..]}],
//    "gps_strips":[{"strip","group","flight","t0","drift_mps":[..]}],
//    "gps_error_frame":"enu", "nav_grade", "dem":{"path","vertical","surface"},
//    "dsm":{"path","vertical"}, "sensor":{"id","f_px","cx","cy","k1","k2","k3","p1","p2"}}
// Only "cameras" (with name, x, y, z, omega, phi, kappa) is required: hand-written truth files
// and those of earlier versions give the rest or not. A point id may be a string or an integer;
// "gps_bias" (top level or in "mounting") is the earlier name of "gps_bias_m". Absent members
// are not written. Reading throws InputError naming the file, the line for bad syntax, and the
// key path with the expected type ("truth.json: cameras[3].omega: expected a number, found a
// string").

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/project/json_codec.h"

namespace aerotri::truth_file {

struct Camera {
  std::string name;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // centre, map CRS
  double omega_deg = 0, phi_deg = 0, kappa_deg = 0;
  // Written by the generator (exposure, flight plan, true GNSS antenna and INS attitude).
  std::optional<double> time;
  std::optional<std::string> group;
  std::optional<int> strip, flight;
  std::optional<double> sweep_deg;
  std::optional<Eigen::Vector3d> antenna;  // map CRS
  std::optional<double> roll_deg, pitch_deg, heading_deg;
};

struct Observation {
  std::string image;
  Eigen::Vector2d px = Eigen::Vector2d::Zero();  // true pixel position
};

struct Point {
  std::string id;
  std::optional<std::string> type;                // "gcp" | "cp"
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // map CRS
  std::vector<Observation> observations;
};

struct Mounting {
  std::optional<Eigen::Vector3d> lever_arm_gps_ins, lever_arm_ins_cam, boresight_deg;
  std::optional<Eigen::Vector3d> gps_bias;  // earlier files: the GPS bias here
};

struct Flight {
  int flight = 0;
  std::vector<int> strips;
  Eigen::Vector3d bias_m = Eigen::Vector3d::Zero();
};

struct Strip {
  int strip = 0;
  std::string group;
  int flight = 0;
  double t0 = 0;
  Eigen::Vector3d drift_mps = Eigen::Vector3d::Zero();
};

struct Raster {
  std::string path, vertical;
  std::optional<std::string> surface;
};

// The true interior orientation, pixels (intrinsics.h parameter order f, cx, cy, k1..p2).
struct Sensor {
  std::optional<std::string> id;
  double f_px = 0, cx = 0, cy = 0, k1 = 0, k2 = 0, k3 = 0, p1 = 0, p2 = 0;
};

struct TruthFile {
  std::optional<std::string> format;  // "aerotri-truth"
  std::optional<int> version;
  std::optional<std::string> preset;
  std::optional<uint64_t> seed;
  std::optional<double> scale;
  std::optional<std::string> crs;
  std::optional<double> gsd_m, flying_height_m;
  std::vector<Camera> cameras;
  std::vector<Point> points;
  std::optional<Mounting> mounting;
  std::optional<Eigen::Vector3d> gps_bias_m, gps_drift_mps;  // metres, m/s, world
  std::optional<double> gps_t0;
  std::vector<Flight> gps_flights;
  std::vector<Strip> gps_strips;
  std::optional<std::string> gps_error_frame, nav_grade;
  std::optional<Raster> dem, dsm;
  std::optional<Sensor> sensor;
};

void to_json(nlohmann::ordered_json& j, const Camera& c);
void from_json(const json_codec::In& in, Camera& c);
void to_json(nlohmann::ordered_json& j, const Observation& o);
void from_json(const json_codec::In& in, Observation& o);
void to_json(nlohmann::ordered_json& j, const Point& p);
void from_json(const json_codec::In& in, Point& p);
void to_json(nlohmann::ordered_json& j, const Mounting& m);
void from_json(const json_codec::In& in, Mounting& m);
void to_json(nlohmann::ordered_json& j, const Flight& f);
void from_json(const json_codec::In& in, Flight& f);
void to_json(nlohmann::ordered_json& j, const Strip& s);
void from_json(const json_codec::In& in, Strip& s);
void to_json(nlohmann::ordered_json& j, const Raster& r);
void from_json(const json_codec::In& in, Raster& r);
void to_json(nlohmann::ordered_json& j, const Sensor& s);
void from_json(const json_codec::In& in, Sensor& s);
void to_json(nlohmann::ordered_json& j, const TruthFile& t);
void from_json(const json_codec::In& in, TruthFile& t);

// Reads and decodes `file`. Throws InputError (file, line for bad syntax, key path) for a file
// that cannot be read or does not follow the schema.
TruthFile ReadTruthFile(const std::filesystem::path& file);
// The text of the file, as WriteTruthFile writes it (one space indent, a final newline).
std::string TruthFileText(const TruthFile& truth);
// Writes the file atomically (the generator's output).
void WriteTruthFile(const TruthFile& truth, const std::filesystem::path& file);

}  // namespace aerotri::truth_file
