#include "core/selection/selection.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <thread>

#include "core/util/error.h"

namespace aerotri::selection {
namespace {

int ThreadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

// Runs fn(index) for index in [0, n) on `threads` threads; stops early when cancelled. The
// first exception of any worker is rethrown after all have joined.
template <typename Fn>
void ParallelFor(size_t n, int threads, Progress& progress, Fn&& fn) {
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    try {
      for (;;) {
        const size_t begin = next.fetch_add(64);
        if (begin >= n || progress.IsCancelled()) return;
        const size_t end = std::min(n, begin + 64);
        for (size_t k = begin; k < end; ++k) fn(k);
      }
    } catch (...) {
      std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
      next.store(n);
    }
  };
  const int t = static_cast<int>(std::min<size_t>(threads, std::max<size_t>(1, n / 64)));
  std::vector<std::thread> pool;
  for (int i = 1; i < t; ++i) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  progress.ThrowIfCancelled();
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

const char* SceneKindName(SceneKind kind) {
  return kind == SceneKind::kDem ? "dem" : "plane";
}

const char* PairReasonName(PairReason reason) {
  switch (reason) {
    case PairReason::kMinPartners:
      return "min_partners";
    case PairReason::kComponents:
      return "components";
    case PairReason::kThresholds:
      break;
  }
  return "thresholds";
}

bool PairReasonFromName(const std::string& name, PairReason* reason) {
  for (PairReason r : {PairReason::kThresholds, PairReason::kMinPartners, PairReason::kComponents})
    if (name == PairReasonName(r)) {
      *reason = r;
      return true;
    }
  return false;
}

std::vector<std::string> SelectionOptions::Check() const {
  std::vector<std::string> problems;
  if (!(min_overlap >= 0.0 && min_overlap < 1.0))
    problems.push_back("selection.min_overlap must be in [0, 1) (got " +
                       std::to_string(min_overlap) + ")");
  if (!(max_angle_deg > 0.0 && max_angle_deg <= 180.0))
    problems.push_back("selection.max_angle_deg must be in (0, 180] (got " +
                       std::to_string(max_angle_deg) + ")");
  if (min_partners < 0)
    problems.push_back("selection.min_partners must be >= 0 (got " + std::to_string(min_partners) +
                       ")");
  if (!(floor_overlap >= 0.0 && floor_overlap < 1.0))
    problems.push_back("selection.floor_overlap must be in [0, 1) (got " +
                       std::to_string(floor_overlap) + ")");
  if (!(connect_max_angle_deg > 0.0 && connect_max_angle_deg <= 180.0))
    problems.push_back("selection.connect_max_angle_deg must be in (0, 180] (got " +
                       std::to_string(connect_max_angle_deg) + ")");
  if (threads < 0)
    problems.push_back("selection.threads must be >= 0 (got " + std::to_string(threads) + ")");
  for (auto& p : view.Check()) problems.push_back("selection." + p);
  return problems;
}

std::vector<std::vector<int>> SelectionResult::Neighbours() const {
  std::vector<std::vector<int>> nb(cameras);
  for (const auto& p : pairs) {
    nb[p.i].push_back(p.j);
    nb[p.j].push_back(p.i);
  }
  for (auto& v : nb) std::sort(v.begin(), v.end());
  return nb;
}

std::vector<std::vector<unsigned char>> SelectionResult::AdjacencyMatrix() const {
  std::vector<std::vector<unsigned char>> m(cameras, std::vector<unsigned char>(cameras, 0));
  for (const auto& p : pairs) m[p.i][p.j] = m[p.j][p.i] = 1;
  return m;
}

std::vector<int> SelectionResult::Components(int* count) const {
  std::vector<int> parent(cameras);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& p : pairs) parent[find(p.i)] = find(p.j);
  std::vector<int> id(cameras, -1), comp(cameras);
  int n = 0;
  for (size_t k = 0; k < cameras; ++k) {
    const int r = find(static_cast<int>(k));
    if (id[r] < 0) id[r] = n++;
    comp[k] = id[r];
  }
  if (count) *count = n;
  return comp;
}

dem::SceneView ViewOf(const SelectionCamera& camera, const Scene& scene,
                      const dem::ViewOptions& options) {
  if (scene.kind == SceneKind::kDem)
    return dem::ViewDem(camera.intrinsics, camera.pose, *scene.dem, options);
  return dem::ViewPlane(camera.intrinsics, camera.pose, scene.plane_z, options);
}

std::pair<double, double> PairOverlap(const SelectionCamera& ci, const dem::SceneView& vi,
                                      const SelectionCamera& cj, const dem::SceneView& vj) {
  if (!vi.valid || !vj.valid) return {0.0, 0.0};
  double ai = 0.0, aj = 0.0;
  auto a = vi.pieces.begin(), b = vj.pieces.begin();
  while (a != vi.pieces.end() && b != vj.pieces.end()) {
    if (a->face < b->face) {
      ++a;
    } else if (b->face < a->face) {
      ++b;
    } else {
      // The same face seen by both: the part both see is the XY intersection of the visible
      // parts, measured in each image through the face's plane.
      if (a->full && b->full) {
        ai += a->image_area;
        aj += b->image_area;
      } else if (a->full) {
        // b's visible part lies inside the whole face that i sees.
        ai += b->complex() ? dem::ImageAreaOf(ci.pose, a->plane, b->xy_set)
                           : dem::ImageAreaOf(ci.pose, a->plane, b->xy);
        aj += b->image_area;
      } else if (b->full) {
        ai += a->image_area;
        aj += a->complex() ? dem::ImageAreaOf(cj.pose, a->plane, a->xy_set)
                           : dem::ImageAreaOf(cj.pose, a->plane, a->xy);
      } else if (!a->complex() && !b->complex()) {
        const dem::Polygon2 q = dem::ClipConvex(a->xy, b->xy);
        if (q.size() >= 3) {
          ai += dem::ImageAreaOf(ci.pose, a->plane, q);
          aj += dem::ImageAreaOf(cj.pose, a->plane, q);
        }
      } else {
        const dem::PolygonSet2 sa = a->complex() ? a->xy_set : dem::ToSet(a->xy);
        const dem::PolygonSet2 sb = b->complex() ? b->xy_set : dem::ToSet(b->xy);
        const dem::PolygonSet2 q = dem::Intersection(sa, sb);
        ai += dem::ImageAreaOf(ci.pose, a->plane, q);
        aj += dem::ImageAreaOf(cj.pose, a->plane, q);
      }
      ++a;
      ++b;
    }
  }
  return {ai / vi.image_area, aj / vj.image_area};
}

SelectionResult SelectViews(const std::vector<SelectionCamera>& cameras, const Scene& scene,
                            const SelectionOptions& options, Progress& progress) {
  if (const auto problems = options.Check(); !problems.empty())
    throw InputError(Location{"", 0, "view selection options"}, problems.front());
  if (scene.kind == SceneKind::kDem && !scene.dem)
    throw InputError("view selection: scene 'dem' requested but no DEM is loaded");
  const int threads = ThreadCount(options.threads);
  SelectionResult result;
  result.scene = scene.kind;
  result.cameras = cameras.size();

  // 1. One view per camera.
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<dem::SceneView> views(cameras.size());
  {
    auto sub = progress.Sub(0.0, 0.4, "views");
    ProgressCounter counter(*sub, cameras.size(), "camera views");
    ParallelFor(cameras.size(), threads, *sub, [&](size_t k) {
      views[k] = ViewOf(cameras[k], scene, options.view);
      counter.Tick();
    });
  }
  std::vector<dem::EnuBox> boxes(cameras.size());
  for (size_t k = 0; k < views.size(); ++k) {
    if (views[k].valid)
      boxes[k] = views[k].box;
    else
      ++result.cameras_without_view;
  }
  result.seconds_views = Seconds(t0);

  // 2. Candidates from the views' XY boxes.
  const auto t1 = std::chrono::steady_clock::now();
  const std::vector<std::pair<int, int>> candidates = IntersectingBoxes(boxes);
  result.candidates = candidates.size();
  progress.ThrowIfCancelled();

  // 3. Angle test first (cheap), then the overlap on both cores. With the connectivity rule on,
  // pairs up to its wider angle are measured too: they form the pool it adds pairs from.
  const bool connectivity = options.min_partners > 0 || options.connect_components;
  const double measure_angle = connectivity
                                   ? std::max(options.max_angle_deg, options.connect_max_angle_deg)
                                   : options.max_angle_deg;
  const double cos_max = std::cos(measure_angle * M_PI / 180.0);
  auto within = [](double angle_deg, double limit_deg) { return angle_deg <= limit_deg + 1e-9; };
  std::vector<ViewPair> pool;
  std::mutex merge_mutex;
  std::atomic<size_t> evaluated{0};
  {
    auto sub = progress.Sub(0.4, 1.0, "pairs");
    ProgressCounter counter(*sub, candidates.size(), "candidate pairs");
    std::vector<ViewPair> selected;
    ParallelFor(candidates.size(), threads, *sub, [&](size_t k) {
      const auto [i, j] = candidates[k];
      counter.Tick();
      const double c = std::clamp(views[i].view_dir.dot(views[j].view_dir), -1.0, 1.0);
      if (c < cos_max - 1e-15) return;
      evaluated.fetch_add(1, std::memory_order_relaxed);
      const auto [oij, oji] = PairOverlap(cameras[i], views[i], cameras[j], views[j]);
      const double o = std::min(oij, oji);
      ViewPair p;
      p.i = i;
      p.j = j;
      p.overlap = o;
      p.overlap_ij = oij;
      p.overlap_ji = oji;
      p.angle_deg = std::acos(c) * 180.0 / M_PI;
      if (o > options.min_overlap && within(p.angle_deg, options.max_angle_deg)) {
        std::lock_guard lock(merge_mutex);
        selected.push_back(p);
      } else if (connectivity && o > options.floor_overlap &&
                 within(p.angle_deg, options.connect_max_angle_deg)) {
        std::lock_guard lock(merge_mutex);
        pool.push_back(p);
      }
    });
    // 4. The connectivity rule over the pool, best overlap first (ties by (i, j), so the
    // result does not depend on the thread schedule).
    std::sort(pool.begin(), pool.end(), [](const ViewPair& a, const ViewPair& b) {
      if (a.overlap != b.overlap) return a.overlap > b.overlap;
      return a.i < b.i || (a.i == b.i && a.j < b.j);
    });
    std::vector<char> taken(pool.size(), 0);
    if (options.min_partners > 0) {
      std::vector<int> degree(cameras.size(), 0);
      for (const auto& p : selected) ++degree[p.i], ++degree[p.j];
      for (size_t k = 0; k < pool.size(); ++k) {
        ViewPair& p = pool[k];
        if (degree[p.i] >= options.min_partners && degree[p.j] >= options.min_partners) continue;
        p.reason = PairReason::kMinPartners;
        ++degree[p.i], ++degree[p.j];
        taken[k] = 1;
        selected.push_back(p);
        ++result.added_min_partners;
      }
    }
    if (options.connect_components) {
      std::vector<int> parent(cameras.size());
      std::iota(parent.begin(), parent.end(), 0);
      auto find = [&](int x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
      };
      for (const auto& p : selected) parent[find(p.i)] = find(p.j);
      for (size_t k = 0; k < pool.size(); ++k) {
        if (taken[k]) continue;
        ViewPair& p = pool[k];
        const int a = find(p.i), b = find(p.j);
        if (a == b) continue;
        parent[a] = b;
        p.reason = PairReason::kComponents;
        selected.push_back(p);
        ++result.added_components;
      }
    }
    std::sort(selected.begin(), selected.end(), [](const ViewPair& a, const ViewPair& b) {
      return a.i < b.i || (a.i == b.i && a.j < b.j);
    });
    result.pairs = std::move(selected);
  }
  result.evaluated = evaluated.load();
  result.seconds_pairs = Seconds(t1);
  progress.Report(1.0, std::to_string(result.pairs.size()) + " pairs selected (" +
                           std::to_string(result.AddedForConnectivity()) +
                           " added for connectivity)");
  return result;
}

}  // namespace aerotri::selection
