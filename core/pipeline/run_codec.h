#pragma once
// The encoding of a stored run (run_types.h) in the workspace: to_json / from_json next to each
// type (json_codec.h: one error style, the key path and the expected type), and the binary
// records of the bulky point and residual lists.
//
// A stored run is a row of the workspace (Workspace::PipelineRuns: settings, report, info JSON)
// with named blobs, host byte order (little endian on every platform Aerotri targets, like the
// keypoints):
//   "model"      JSON text: {"format":1, "crs", "origin":[lat,lon,h], "sensors":[..],
//                "cameras":[..], "mounting":{..}, "gps_bias_m":[[..]], "point_ids":{index:id},
//                "check_points":[..], "gcps":[..], "adjustment":{..}}
//   "points"     "ATP1" + uint64 count + count x {float64 x, y, z, mean_error_px;
//                int32 track_length; uint8 kind (0 tie, 1 gcp, 2 cp); uint8 active}
//   "residuals"  "ATR1" + uint64 count + count x {int32 camera, point; float64 px, py, dx, dy,
//                sigma_px; uint8 kind; uint8 inlier}
//   "selection"  JSON text (to_json of StoredSelection), absent when the run had none
// Fixed-size binary records because a block has up to 10^6 observations (JSON would be ~100 MB
// and seconds to parse). NaN numbers are written as null and read back as NaN.
//
// Readers throw InputError at the workspace and the key path ("run 12 model.cameras[3].pose.C":
// "expected an array of 3 elements, found a string (the stored run data is corrupt; delete
// the run)").

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/pipeline/run_types.h"
#include "core/project/json_codec.h"

namespace aerotri {

// Poses and mountings as the run model writes them: {"C":[..], "R_cam_from_world":[9]} and
// {"lever_arm_gps_ins", "lever_arm_ins_cam", "boresight_deg", "R_cam_from_ins_nominal"}.
void to_json(nlohmann::ordered_json& j, const Pose& pose);
void from_json(const json_codec::In& in, Pose& pose);
void to_json(nlohmann::ordered_json& j, const Mounting& mounting);
void from_json(const json_codec::In& in, Mounting& mounting);

}  // namespace aerotri

namespace aerotri::pipeline {

// The info row: the 14 keys of a run list line (id, created and label are columns of their
// own). Reading keeps the default of an absent or null key (rows of older versions).
void to_json(nlohmann::ordered_json& j, const RunInfo& info);
void from_json(const json_codec::In& in, RunInfo& info);

void to_json(nlohmann::ordered_json& j, const StoredSensor& sensor);
void from_json(const json_codec::In& in, StoredSensor& sensor);
void to_json(nlohmann::ordered_json& j, const StoredCamera& camera);
void from_json(const json_codec::In& in, StoredCamera& camera);
void to_json(nlohmann::ordered_json& j, const StoredControlError& error);
void from_json(const json_codec::In& in, StoredControlError& error);
void to_json(nlohmann::ordered_json& j, const StoredOutlierRound& round);
void from_json(const json_codec::In& in, StoredOutlierRound& round);
void to_json(nlohmann::ordered_json& j, const StoredAdjustment& adjustment);
void from_json(const json_codec::In& in, StoredAdjustment& adjustment);

// A selection: {"scene","created","min_overlap","max_angle_deg","candidates","plane_z",
// "dem_faces","images":[names],"has_camera":[0|1],"pairs":[[i,j,overlap,overlap_ij,overlap_ji,
// angle_deg(,reason)]]}. A pair's 7th element names the connectivity rule that added it
// (absent: the thresholds).
void to_json(nlohmann::ordered_json& j, const StoredViewPair& pair);
void from_json(const json_codec::In& in, StoredViewPair& pair);
void to_json(nlohmann::ordered_json& j, const StoredSelection& selection);
void from_json(const json_codec::In& in, StoredSelection& selection);

namespace run_codec {

// The "model" blob: everything of a StoredRun but its info, settings, report, the point and
// residual records and the selection. Reading needs run.points (the point ids index them).
nlohmann::ordered_json ModelToJson(const StoredRun& run);
void ModelFromJson(const json_codec::In& model, StoredRun& run);

// The binary records. `where` names the blob in errors ("aerotri.db (run 12 points)").
std::string PointsToBytes(const std::vector<StoredPoint>& points);
std::vector<StoredPoint> PointsFromBytes(const std::string& bytes, const std::string& where);
std::string ResidualsToBytes(const std::vector<StoredResidual>& residuals);
// Camera and point indices are checked against the counts.
std::vector<StoredResidual> ResidualsFromBytes(const std::string& bytes, size_t cameras,
                                               size_t points, const std::string& where);

// The note of every stored-run error message.
inline constexpr const char* kCorrupt = "the stored run data is corrupt; delete the run";

}  // namespace run_codec
}  // namespace aerotri::pipeline
