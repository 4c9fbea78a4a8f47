#pragma once
// What one camera sees of the scene approximation: the ground plane or the DEM TIN.
//
// Coordinates:
//  - World: the computation frame (ENU metres).
//  - Image regions are in normalised, undistorted image coordinates n = (X/Z, Y/Z) of the
//    camera frame (x right, y down, z forward); areas there are proportional to pixel areas of
//    an ideal camera (factor f^2), so area ratios are the same as in pixels. A camera with lens
//    distortion uses the convex hull of its undistorted image border.
//  - Scene pieces are stored as polygons in world XY: every scene face is a non-vertical plane
//    z = p0 + p1 x + p2 y (the ground plane is p1 = p2 = 0), so a region of a face is described
//    exactly by its XY projection, and a region seen by two cameras is an XY intersection.
//
// The far end of oblique views: rays that reach the plane (or the DEM's bottom plane) farther
// than ViewOptions::horizon_range_factor times the camera's height above it are cut away by a
// straight line in the image parallel to the horizon. So an image that shows the horizon gives
// a finite, clipped region instead of an unbounded one.
//
// Thread safety: free functions on const inputs; safe to call concurrently.

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/intrinsics.h"
#include "core/camera/pose.h"
#include "core/dem/polygon.h"
#include "core/dem/raster.h"
#include "core/dem/surface.h"

namespace aerotri::dem {

struct ViewOptions {
  // Near clipping distance along the optical axis, metres.
  double near_m = 0.5;
  // Scene points farther (horizontally) than this many heights of the camera above the ground
  // plane / the DEM's bottom plane are not part of the view. Must be > 1.
  double horizon_range_factor = 10.0;
  // Samples per image edge for the image region of a camera with lens distortion (>= 1).
  int border_samples = 8;

  std::vector<std::string> Check() const;
};

// The image region in normalised coordinates, counter-clockwise.
Polygon2 ImageRegion(const Intrinsics& k, int border_samples = 8);

// ---- Back-projection -----------------------------------------------------------------------

// The nearest intersection of the ray through pixel px with the DEM; nullopt: no hit.
std::optional<Eigen::Vector3d> BackProjectToDem(const Intrinsics& k, const Pose& pose,
                                                const Eigen::Vector2d& px,
                                                const DemSurface& surface);
// Intersection of the ray through px with the plane z = plane_z. nullopt when the ray is
// parallel to the plane or meets it behind the camera (at or above the horizon of an oblique
// view), or farther than max_range_m horizontally from the camera.
std::optional<Eigen::Vector3d> BackProjectToPlane(
    const Intrinsics& k, const Pose& pose, const Eigen::Vector2d& px, double plane_z,
    double max_range_m = std::numeric_limits<double>::infinity());

// ---- Views -----------------------------------------------------------------------------------

// One scene face seen by a camera: the visible part as XY polygons.
struct ViewPiece {
  int face = 0;             // DEM face index (0 for the ground plane)
  Eigen::Vector3d plane;    // z = plane[0] + plane[1] x + plane[2] y
  Polygon2 xy;              // visible part when it is one convex polygon...
  PolygonSet2 xy_set;       // ...or else the visible set (hidden parts removed)
  bool full = false;        // the whole face is visible (xy is the face triangle)
  double image_area = 0.0;  // area of the visible part in this camera's image (normalised)
  bool complex() const { return xy.empty(); }
};

struct SceneView {
  bool valid = false;         // false: the camera sees nothing of the scene
  EnuBox box;                 // XY box of the frustum section through the scene (candidates)
  double image_area = 0.0;    // A: area of the image region (normalised units)
  double visible_area = 0.0;  // area of the image covered by scene pieces (normalised)
  Eigen::Vector3d view_dir = Eigen::Vector3d::UnitZ();  // unit optical axis, world
  std::vector<ViewPiece> pieces;                        // sorted by face
  size_t occluded_faces = 0;  // faces whose visible part needed hidden-region removal
};

// The XY box of the camera's frustum between the planes z = bottom and z = top (with the
// horizon cut on the bottom plane), clipped to `extent`. Handles a camera below the top plane
// (the box then includes the camera and the range of its upward/horizontal rays). nullopt if
// the frustum misses the slab or the extent.
std::optional<EnuBox> FrustumBox(const Intrinsics& k, const Pose& pose, double bottom, double top,
                                 const EnuBox& extent, const ViewOptions& options = {});

// The view of the ground plane z = plane_z.
SceneView ViewPlane(const Intrinsics& k, const Pose& pose, double plane_z,
                    const ViewOptions& options = {});

// The view of the DEM: faces in the frustum box (2D box index), back faces dropped, clipped
// at the near plane, projected, rejected Cohen-Sutherland style against the image box, clipped
// to the image region; parts hidden by faces in front are removed with CGAL Boolean set
// operations.
SceneView ViewDem(const Intrinsics& k, const Pose& pose, const DemSurface& surface,
                  const ViewOptions& options = {});

// Maps an XY point on the scene face `plane` into the camera's normalised image coordinates.
// nullopt if it is not in front of the camera.
std::optional<Eigen::Vector2d> ProjectPlanePoint(const Pose& pose, const Eigen::Vector3d& plane,
                                                 const Eigen::Vector2d& xy);
// Image area (normalised units) of an XY region on the scene face `plane`; the region must lie
// in front of the camera.
double ImageAreaOf(const Pose& pose, const Eigen::Vector3d& plane, const Polygon2& xy);
double ImageAreaOf(const Pose& pose, const Eigen::Vector3d& plane, const PolygonSet2& xy);

}  // namespace aerotri::dem
