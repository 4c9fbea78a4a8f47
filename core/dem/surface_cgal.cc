// DemSurface: CGAL Surface_mesh + edge-collapse simplification + AABB tree. The only file of
// core/dem that includes the CGAL mesh headers (slow to compile).

// GCC reports a false "may be used uninitialized" inside Eigen's 4x4 quadric matrices that
// CGAL's Garland-Heckbert policies copy; the matrices are always initialised there.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_distance_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/dem/surface.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::dem {
namespace {

namespace SMS = CGAL::Surface_mesh_simplification;
using K = CGAL::Simple_cartesian<double>;
using Point3 = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point3>;
using Triangle3 = K::Triangle_3;
using TriIt = std::vector<Triangle3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

// Stops the collapse at a face-count target (faces ~ 2/3 edges on a disc-like mesh) or when the
// cheapest remaining collapse costs more than the error bound (plane-quadric cost: a sum of
// squared distances, so its square root is a lower bound of the introduced error).
struct StopPredicate {
  size_t min_edges = 0;
  double max_cost = std::numeric_limits<double>::infinity();
  template <typename F, typename Profile>
  bool operator()(const F& cost, const Profile&, std::size_t, std::size_t edges) const {
    return edges <= min_edges || static_cast<double>(cost) > max_cost;
  }
};

// Rejects collapses that would fold a face over in XY or make it (nearly) vertical: the TIN
// must stay a height field so that "the height at (x, y)" stays defined.
struct HeightFieldFilter {
  template <typename Profile>
  boost::optional<typename Profile::Point> operator()(
      const Profile& profile, boost::optional<typename Profile::Point> op) const {
    if (!op) return op;
    const auto& vpm = profile.vertex_point_map();
    const auto& tris = profile.triangles();
    auto it = tris.begin();
    if (profile.left_face_exists()) ++it;
    if (profile.right_face_exists()) ++it;
    for (; it != tris.end(); ++it) {
      // The second vertex of each star triangle is the one that moves to *op.
      const Point3& p = get(vpm, it->v0);
      const Point3& r = get(vpm, it->v2);
      const Point3& q = *op;
      const double ax = q.x() - p.x(), ay = q.y() - p.y(), az = q.z() - p.z();
      const double bx = r.x() - p.x(), by = r.y() - p.y(), bz = r.z() - p.z();
      const double nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
      // At most ~84 degrees of slope, and counter-clockwise from above.
      if (!(nz > 0.1 * std::sqrt(nx * nx + ny * ny + nz * nz))) return boost::none;
    }
    return op;
  }
};

// A uniform grid over the XY extent; each cell lists the faces whose XY box overlaps it.
class FaceIndex {
 public:
  void Build(const std::vector<Eigen::Vector3d>& v, const std::vector<std::array<int, 3>>& f,
             const EnuBox& extent) {
    box_ = extent;
    const double area = std::max(extent.sizes().prod(), 1e-6);
    const double cell = std::sqrt(area / std::max<size_t>(f.size(), 1)) * 1.5;
    nx_ = std::clamp(static_cast<int>(extent.sizes().x() / cell) + 1, 1, 4096);
    ny_ = std::clamp(static_cast<int>(extent.sizes().y() / cell) + 1, 1, 4096);
    sx_ = nx_ / std::max(extent.sizes().x(), 1e-9);
    sy_ = ny_ / std::max(extent.sizes().y(), 1e-9);
    std::vector<std::array<int, 4>> ranges(f.size());
    boxes_.resize(f.size());
    std::vector<int> counts(static_cast<size_t>(nx_) * ny_ + 1, 0);
    for (size_t k = 0; k < f.size(); ++k) {
      EnuBox b;
      for (int i : f[k]) b.extend(v[i].head<2>());
      boxes_[k] = b;
      ranges[k] = {CellX(b.min().x()), CellY(b.min().y()), CellX(b.max().x()), CellY(b.max().y())};
      for (int y = ranges[k][1]; y <= ranges[k][3]; ++y)
        for (int x = ranges[k][0]; x <= ranges[k][2]; ++x) ++counts[y * nx_ + x + 1];
    }
    for (size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
    start_ = counts;
    items_.resize(counts.back());
    for (size_t k = 0; k < f.size(); ++k)
      for (int y = ranges[k][1]; y <= ranges[k][3]; ++y)
        for (int x = ranges[k][0]; x <= ranges[k][2]; ++x)
          items_[counts[y * nx_ + x]++] = static_cast<int>(k);
  }

  template <typename Fn>
  void ForCell(double x, double y, Fn&& fn) const {
    const int c = CellY(y) * nx_ + CellX(x);
    for (int k = start_[c]; k < start_[c + 1]; ++k) fn(items_[k]);
  }
  void Query(const EnuBox& b, std::vector<int>* out) const {
    const size_t first = out->size();
    if (!b.intersects(box_)) return;
    for (int y = CellY(b.min().y()); y <= CellY(b.max().y()); ++y)
      for (int x = CellX(b.min().x()); x <= CellX(b.max().x()); ++x) {
        const int c = y * nx_ + x;
        out->insert(out->end(), items_.begin() + start_[c], items_.begin() + start_[c + 1]);
      }
    std::sort(out->begin() + first, out->end());
    out->erase(std::unique(out->begin() + first, out->end()), out->end());
    out->erase(std::remove_if(out->begin() + first, out->end(),
                              [&](int k) { return !boxes_[k].intersects(b); }),
               out->end());
  }

 private:
  int CellX(double x) const {
    return std::clamp(static_cast<int>((x - box_.min().x()) * sx_), 0, nx_ - 1);
  }
  int CellY(double y) const {
    return std::clamp(static_cast<int>((y - box_.min().y()) * sy_), 0, ny_ - 1);
  }
  EnuBox box_;
  int nx_ = 1, ny_ = 1;
  double sx_ = 1, sy_ = 1;
  std::vector<int> start_, items_;
  std::vector<EnuBox> boxes_;
};

}  // namespace

struct DemSurface::Impl {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
  std::vector<Eigen::Vector3d> normals;
  std::vector<Triangle3> triangles;
  Tree tree;
  FaceIndex index;
  EnuBox extent;
  double bottom = 0, top = 0, max_vertical_error = 0;

  void Build() {
    extent = EnuBox();
    bottom = std::numeric_limits<double>::infinity();
    top = -bottom;
    for (const auto& p : vertices) {
      extent.extend(p.head<2>());
      bottom = std::min(bottom, p.z());
      top = std::max(top, p.z());
    }
    normals.resize(faces.size());
    triangles.clear();
    triangles.reserve(faces.size());
    for (size_t k = 0; k < faces.size(); ++k) {
      const auto& a = vertices[faces[k][0]];
      const auto& b = vertices[faces[k][1]];
      const auto& c = vertices[faces[k][2]];
      Eigen::Vector3d n = (b - a).cross(c - a);
      normals[k] = n.norm() > 0 ? n.normalized() : Eigen::Vector3d::UnitZ();
      triangles.emplace_back(Point3(a.x(), a.y(), a.z()), Point3(b.x(), b.y(), b.z()),
                             Point3(c.x(), c.y(), c.z()));
    }
    tree.rebuild(triangles.begin(), triangles.end());
    tree.accelerate_distance_queries();
    // Force the lazy structures now so that concurrent const queries never build them.
    if (!triangles.empty()) tree.closest_point(Point3(vertices[0].x(), vertices[0].y(), top + 1));
    index.Build(vertices, faces, extent);
  }

  // Height of face k at (x, y) if (x, y) lies inside its XY projection.
  std::optional<double> FaceHeight(int k, double x, double y) const {
    const auto& a = vertices[faces[k][0]];
    const auto& b = vertices[faces[k][1]];
    const auto& c = vertices[faces[k][2]];
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (det <= 0) return std::nullopt;
    const double l1 = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / det;
    const double l2 = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
    const double eps = 1e-12;
    if (l1 < -eps || l2 < -eps || l1 + l2 > 1 + eps) return std::nullopt;
    return a.z() + l1 * (b.z() - a.z()) + l2 * (c.z() - a.z());
  }

  std::optional<double> HeightAt(double x, double y) const {
    std::optional<double> h;
    index.ForCell(x, y, [&](int k) {
      if (!h) h = FaceHeight(k, x, y);
    });
    return h;
  }
};

std::vector<std::string> TinOptions::Check() const {
  std::vector<std::string> problems;
  if (!(max_error_m >= 0.0))
    problems.push_back("dem.tin.max_error_m must be >= 0 (got " + std::to_string(max_error_m) +
                       ")");
  if (max_faces != 0 && max_faces < 2)
    problems.push_back("dem.tin.max_faces must be 0 (no target) or >= 2");
  return problems;
}

DemSurface DemSurface::FromGrid(const DemGrid& grid, const TinOptions& options,
                                Progress& progress) {
  if (const auto problems = options.Check(); !problems.empty())
    throw InputError(Location{"", 0, "TIN options"}, problems.front());
  progress.Report(0.0, "triangulating DEM");
  const int cols = grid.cols(), rows = grid.rows();
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vid(static_cast<size_t>(cols) * rows);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Eigen::Vector3d p = grid.Node(c, r);
      vid[static_cast<size_t>(r) * cols + c] = mesh.add_vertex(Point3(p.x(), p.y(), p.z()));
    }
  auto V = [&](int c, int r) { return vid[static_cast<size_t>(r) * cols + c]; };
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < cols; ++c) {
      // Split along the diagonal with the smaller height change (keeps ridges and valleys).
      const double d1 = std::abs(grid.z(c, r) - grid.z(c + 1, r + 1));
      const double d2 = std::abs(grid.z(c + 1, r) - grid.z(c, r + 1));
      if (d1 <= d2) {
        mesh.add_face(V(c, r), V(c + 1, r), V(c + 1, r + 1));
        mesh.add_face(V(c, r), V(c + 1, r + 1), V(c, r + 1));
      } else {
        mesh.add_face(V(c, r), V(c + 1, r), V(c, r + 1));
        mesh.add_face(V(c + 1, r), V(c + 1, r + 1), V(c, r + 1));
      }
    }
  progress.ThrowIfCancelled();

  const size_t full_faces = mesh.number_of_faces();
  const bool simplify =
      (options.max_faces > 0 && options.max_faces < full_faces) || options.max_error_m > 0.0;
  if (simplify) {
    progress.Report(0.1, "simplifying TIN");
    // The border is kept fixed: the TIN must cover the DEM's full extent.
    auto constrained = mesh.add_property_map<Mesh::Edge_index, bool>("e:constrained", false).first;
    for (auto e : mesh.edges()) constrained[e] = mesh.is_border(e);
    StopPredicate stop;
    if (options.max_faces > 0) stop.min_edges = options.max_faces * 3 / 2;
    if (options.max_error_m > 0.0) stop.max_cost = options.max_error_m * options.max_error_m;
    using GH = SMS::GarlandHeckbert_plane_policies<Mesh, K>;
    GH gh(mesh);
    auto collapse = [&](const auto& placement) {
      SMS::edge_collapse(mesh, stop,
                         CGAL::parameters::get_cost(gh.get_cost())
                             .get_placement(placement)
                             .filter(HeightFieldFilter())
                             .edge_is_constrained_map(constrained));
    };
    if (options.max_error_m > 0.0) {
      // Rejects placements farther than the bound from the input surface (an AABB query per
      // candidate, paid only when an error bound is asked for).
      collapse(SMS::Bounded_distance_placement<GH::Get_placement, K>(options.max_error_m,
                                                                     gh.get_placement()));
    } else {
      collapse(gh.get_placement());
    }
    mesh.collect_garbage();
    progress.ThrowIfCancelled();
  }

  auto impl = std::make_shared<Impl>();
  std::vector<int> new_index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), -1);
  for (auto v : mesh.vertices()) {
    const Point3& p = mesh.point(v);
    new_index[v.idx()] = static_cast<int>(impl->vertices.size());
    impl->vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto f : mesh.faces()) {
    std::array<int, 3> tri{};
    int i = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) tri[i++] = new_index[v.idx()];
    impl->faces.push_back(tri);
  }
  progress.Report(0.8, "building AABB tree");
  impl->Build();
  if (simplify) {
    double err = 0;
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const Eigen::Vector3d p = grid.Node(c, r);
        if (auto h = impl->HeightAt(p.x(), p.y())) err = std::max(err, std::abs(*h - p.z()));
      }
    impl->max_vertical_error = err;
    LogInfo("DEM TIN: " + std::to_string(full_faces) + " -> " + std::to_string(impl->faces.size()) +
            " faces, max vertical error " + std::to_string(err) + " m");
  }
  progress.Report(1.0, "TIN ready");
  return DemSurface(std::move(impl));
}

const std::vector<Eigen::Vector3d>& DemSurface::vertices() const {
  return impl_->vertices;
}
const std::vector<std::array<int, 3>>& DemSurface::faces() const {
  return impl_->faces;
}
Eigen::Vector3d DemSurface::FaceNormal(int face) const {
  return impl_->normals[face];
}
double DemSurface::bottom() const {
  return impl_->bottom;
}
double DemSurface::top() const {
  return impl_->top;
}
EnuBox DemSurface::extent() const {
  return impl_->extent;
}
double DemSurface::max_vertical_error() const {
  return impl_->max_vertical_error;
}

std::optional<RayHit> DemSurface::IntersectRay(const Eigen::Vector3d& origin,
                                               const Eigen::Vector3d& dir) const {
  const double n = dir.norm();
  if (!(n > 0) || !origin.allFinite() || !dir.allFinite()) return std::nullopt;
  const Eigen::Vector3d d = dir / n;
  const K::Ray_3 ray(Point3(origin.x(), origin.y(), origin.z()), K::Vector_3(d.x(), d.y(), d.z()));
  const auto hit = impl_->tree.first_intersection(ray);
  if (!hit) return std::nullopt;
  const Point3* p = boost::get<Point3>(&hit->first);
  if (!p) {
    // The ray runs inside a face's plane (grazing): take the segment's start.
    const K::Segment_3* s = boost::get<K::Segment_3>(&hit->first);
    if (!s) return std::nullopt;
    p = &s->source();
  }
  RayHit r;
  r.point = Eigen::Vector3d(p->x(), p->y(), p->z());
  r.t = (r.point - origin).dot(d);
  r.face = static_cast<int>(hit->second - impl_->triangles.begin());
  return r;
}

std::optional<double> DemSurface::HeightAt(double x, double y) const {
  return impl_->HeightAt(x, y);
}

std::optional<double> DemSurface::SignedVerticalDistance(const Eigen::Vector3d& p) const {
  const auto h = impl_->HeightAt(p.x(), p.y());
  if (!h) return std::nullopt;
  return p.z() - *h;
}

double DemSurface::SignedDistance(const Eigen::Vector3d& p) const {
  const auto cp = impl_->tree.closest_point_and_primitive(Point3(p.x(), p.y(), p.z()));
  const Eigen::Vector3d q(cp.first.x(), cp.first.y(), cp.first.z());
  const double d = (p - q).norm();
  // Side: vertical comparison where defined (robust at edges and vertices), else the normal.
  if (const auto h = impl_->HeightAt(p.x(), p.y())) return p.z() >= *h ? d : -d;
  const int face = static_cast<int>(cp.second - impl_->triangles.begin());
  return (p - q).dot(impl_->normals[face]) >= 0 ? d : -d;
}

Eigen::Vector3d DemSurface::ClosestPoint(const Eigen::Vector3d& p) const {
  const Point3 q = impl_->tree.closest_point(Point3(p.x(), p.y(), p.z()));
  return {q.x(), q.y(), q.z()};
}

void DemSurface::FacesInBox(const EnuBox& box, std::vector<int>* faces) const {
  impl_->index.Query(box, faces);
}

}  // namespace aerotri::dem
