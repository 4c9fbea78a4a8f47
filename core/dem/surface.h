#pragma once
// The scene surface: a TIN in the computation frame (ENU metres) built from a DemGrid with
// CGAL, optionally simplified by edge collapse (CGAL Surface_mesh_simplification, Garland-
// Heckbert plane quadrics), queried through a CGAL AABB tree (rays, closest points) and a 2D
// bucket index over the faces' XY boxes (height lookups, face queries by box).
//
// Conventions:
//  - Faces are counter-clockwise seen from above (normals point up, +z). The TIN is a height
//    field: simplification rejects collapses that would fold a face over in XY.
//  - bottom() / top() are the touching planes z = min and z = max of the vertices: every point
//    of the surface lies between them.
//  - Distances are metres. Signed distances are positive above the surface (p.z larger than the
//    terrain below/above it), negative below.
//
// Thread safety: immutable after construction; every const member may be called concurrently
// (the AABB tree and its distance accelerator are built eagerly in the constructor). Copies
// share the immutable data.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/dem/raster.h"
#include "core/util/progress.h"

namespace aerotri::dem {

struct TinOptions {
  // Simplify until at most this many faces remain (0 = no face-count target).
  size_t max_faces = 0;
  // Simplify while the collapse cost stays within this distance, metres (0 = no error target).
  // The achieved maximum vertical deviation of the grid nodes from the TIN is measured
  // afterwards (DemSurface::max_vertical_error()).
  double max_error_m = 0.0;
  // With both targets 0 the full-resolution grid TIN is kept.

  std::vector<std::string> Check() const;
};

struct RayHit {
  Eigen::Vector3d point;  // ENU
  double t = 0.0;         // distance along the (unit) ray direction, metres
  int face = -1;          // index into faces()
};

class DemSurface {
 public:
  // Triangulates the grid (two faces per cell, split along the diagonal with the smaller height
  // difference), simplifies it per options and builds the query structures. Throws InputError
  // if the options are invalid. Reports progress; honours cancellation.
  static DemSurface FromGrid(const DemGrid& grid, const TinOptions& options, Progress& progress);

  const std::vector<Eigen::Vector3d>& vertices() const;
  const std::vector<std::array<int, 3>>& faces() const;
  size_t num_faces() const { return faces().size(); }
  // Unit upward normal of a face.
  Eigen::Vector3d FaceNormal(int face) const;

  double bottom() const;  // z of the bottom touching plane
  double top() const;     // z of the top touching plane
  EnuBox extent() const;  // XY extent of the vertices
  // Max |grid z - TIN z| over the grid nodes after simplification (0 without simplification).
  double max_vertical_error() const;

  // Nearest intersection of the ray origin + t * dir, t > 0 (dir need not be unit length; the
  // returned t is in metres along the normalised direction). nullopt: no hit.
  std::optional<RayHit> IntersectRay(const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& dir) const;
  // Terrain height at (x, y); nullopt outside the TIN.
  std::optional<double> HeightAt(double x, double y) const;
  // p.z - HeightAt(p.x, p.y); nullopt outside the TIN.
  std::optional<double> SignedVerticalDistance(const Eigen::Vector3d& p) const;
  // Euclidean distance to the closest point of the surface, signed (+ above, - below).
  double SignedDistance(const Eigen::Vector3d& p) const;
  Eigen::Vector3d ClosestPoint(const Eigen::Vector3d& p) const;

  // Appends the faces whose XY bounding boxes overlap the box (each once, ascending).
  void FacesInBox(const EnuBox& box, std::vector<int>* faces) const;

  struct Impl;

 private:
  explicit DemSurface(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

}  // namespace aerotri::dem
