#pragma once
// Exports of a stored run (run_store.h) for other tools: adjusted poses as CSV in the project
// CRS, the sparse cloud as PLY, and a COLMAP text model.
//
// Every function works on a StoredRun alone (no project, no workspace). Writers throw
// InputError naming the file when it cannot be written, and InputError naming the item when the
// run cannot be expressed in the format (e.g. a sensor with skew for COLMAP).

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/pipeline/run_store.h"

namespace aerotri::pipeline {

// ---- adjusted poses CSV ------------------------------------------------------------------

enum class PoseAttitude {
  // name,x,y,z,omega,phi,kappa: photogrammetric omega/phi/kappa of the camera against the map
  // grid axes (core/camera/attitude.h), exactly like cameras.csv (report.h).
  kOmegaPhiKappa,
  // name,x,y,z,roll,pitch,heading: the INS body attitude against local NED (at the GPS antenna,
  // as the pose importer reads it),
  // from the adjusted camera rotation through the adjusted mounting
  // (R_world_from_ins = R_cam_from_world^T R_cam_from_ins, core/camera/mounting.h).
  kRollPitchHeading,
};
// "opk" | "rpy" (nullopt otherwise).
std::optional<PoseAttitude> PoseAttitudeFromName(const std::string& name);

// Adjusted poses of the cameras that took part. x,y,z: the camera's projection centre in the
// project CRS (metres with 4 decimals; geographic CRS: degrees with 9); angles in degrees with
// 9 decimals. Names with ',' or '"' are quoted (RFC 4180).
std::string AdjustedPosesCsv(const StoredRun& run, PoseAttitude attitude);

// ---- sparse cloud PLY --------------------------------------------------------------------

enum class PlyEncoding { kBinary, kAscii };  // binary: binary_little_endian 1.0
enum class PlyColour { kTrackLength, kReprojectionError };

struct PlyOptions {
  PlyEncoding encoding = PlyEncoding::kBinary;
  PlyColour colour = PlyColour::kTrackLength;
  // true: coordinates in the project CRS (double precision; geographic CRS give degrees);
  // false: the ENU computation frame around StoredRun::origin.
  bool map_coordinates = true;
  bool include_removed = false;  // also points removed as outliers
};

// Vertex properties: double x y z, uchar red green blue (colour ramp over the chosen
// attribute: track length from 2 to its maximum, error from 0 to its 99th percentile), int
// track_length, float error_px (mean reprojection error, -1 when none), uchar kind (0 tie,
// 1 gcp, 2 cp). Comment lines name the frame, the CRS and the origin. Tie and control points
// that are active (plus removed ones when asked for).
std::string SparseCloudPly(const StoredRun& run, const PlyOptions& options = {});

// The ramp used for the colours: t in [0, 1] (clamped) from dark blue through green to red.
std::array<uint8_t, 3> ColourRamp(double t);

// ---- COLMAP text model -------------------------------------------------------------------

// cameras.txt / images.txt / points3D.txt as COLMAP (3.x) reads them:
//  - one COLMAP camera per sensor: OPENCV (fx fy cx cy k1 k2 p1 p2) when k3 == 0, else
//    FULL_OPENCV (… k1 k2 p1 p2 k3 k4 k5 k6 with k4 = k5 = k6 = 0); the Brown model of
//    core/camera/intrinsics.h is exactly COLMAP's OpenCV model then. COLMAP has no skew: a
//    sensor with skew != 0 is an InputError.
//  - pixel origin: COLMAP puts (0,0) at the top-left CORNER of the image, Aerotri at the
//    centre of the top-left pixel, so cx, cy and every 2D point are shifted by +0.5 px.
//  - images.txt: qvec (w x y z) and tvec of R_cam_from_world, t = -R C, in COLMAP's world
//    frame = the ENU computation frame of the run (metres); a comment line names the CRS and
//    the origin (lat, lon, h). Only cameras that took part; image ids 1.. in run order.
//  - POINTS2D: every inlier observation of an exported point (x y POINT3D_ID).
//  - points3D.txt: active tie points and GCPs/CPs, ids 1.., RGB by track length (ColourRamp),
//    ERROR = mean reprojection error (px), track = (IMAGE_ID, POINT2D_IDX).
struct ColmapModel {
  std::string cameras, images, points3D;
};
ColmapModel MakeColmapModel(const StoredRun& run);
// Writes dir/cameras.txt, images.txt, points3D.txt (dir created if needed).
void WriteColmapModel(const StoredRun& run, const std::filesystem::path& dir);

// Writes text to a file; InputError naming the file on failure.
void WriteTextFile(const std::filesystem::path& path, const std::string& text);

}  // namespace aerotri::pipeline
