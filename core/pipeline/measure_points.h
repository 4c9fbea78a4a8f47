#pragma once
// Measuring control points in a project's images (issue 18; the adapter of
// core/measure/transfer.h): each point located as for its suggestions (SuggestControlPoint,
// from its manual observations only, with the measured GPS/INS poses), predicted in every image
// it falls inside, and measured there by target detection and/or least-squares matching from
// its best manual observation. Image pixels are read as windows through GDAL (ReadGray), never
// whole images. The scene plane at the point (rectification for LSM) is the DEM's tangent plane
// there (height differences over +-5 m), else the horizontal plane through it.
//
// Manual observations (source "" or "manual") are never replaced: their images are skipped.
// ApplyMeasurements replaces a point's earlier automatic observations ("auto-*") by the new
// measured ones.

#include <string>
#include <vector>

#include "core/measure/transfer.h"
#include "core/project/project.h"
#include "core/sfm/point_suggestion.h"
#include "core/util/progress.h"

namespace aerotri::pipeline {

struct PointMeasurement {
  std::string point;
  sfm::PointPosition position;
  std::vector<std::string> images;                 // per result, the image name
  std::vector<measure::ImageMeasurement> results;  // images where the point is predicted
  std::vector<std::string> manual;                 // images skipped: a manual observation
  double seconds = 0;                              // wall time of this point
};

// Whether an observation was placed by an operator (never overwritten).
bool IsManualObservation(const Observation& o);

// point_ids empty: every control point. Throws InputError naming the project file for an
// unknown point id or an image that cannot be read.
std::vector<PointMeasurement> MeasureControlPoints(const Project& project,
                                                   const std::vector<std::string>& point_ids,
                                                   const measure::MeasureOptions& options,
                                                   Progress& progress);

// Writes the measured observations (sigma_px, source) into the project; returns their number.
int ApplyMeasurements(Project& project, const std::vector<PointMeasurement>& measurements);

}  // namespace aerotri::pipeline
