#include "core/sfm/tracks.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <unordered_map>

#include "core/util/error.h"

namespace aerotri::sfm {
namespace {

// Union-find with path halving and union by size.
class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), size_t{0});
  }
  size_t Find(size_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  // Returns the new root.
  size_t Unite(size_t a, size_t b) {
    a = Find(a);
    b = Find(b);
    if (a == b) return a;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
    return a;
  }

 private:
  std::vector<size_t> parent_;
  std::vector<size_t> size_;
};

struct Edge {
  size_t a, b;  // node ids
};

}  // namespace

std::vector<std::string> TrackOptions::Check() const {
  std::vector<std::string> problems;
  if (min_track_length < 2)
    problems.push_back("min_track_length must be at least 2 (got " +
                       std::to_string(min_track_length) + ")");
  return problems;
}

std::vector<Track> BuildTracks(const std::vector<PairMatches>& pairs, const TrackOptions& options,
                               TrackStats* stats_out) {
  TrackStats stats;
  // Node ids for every feature that occurs in a match.
  std::map<FeatureRef, size_t> ids;
  std::vector<FeatureRef> nodes;
  std::vector<Edge> edges;
  auto id_of = [&](const FeatureRef& f) {
    auto [it, inserted] = ids.emplace(f, nodes.size());
    if (inserted) nodes.push_back(f);
    return it->second;
  };
  // Canonical pair order (see tracks.h): node ids, component order and the greedy split follow
  // the edge order, so the input order must not leak into the tracks.
  std::vector<size_t> order(pairs.size());
  std::iota(order.begin(), order.end(), size_t{0});
  auto key = [&pairs](size_t p) {
    return std::pair{std::min(pairs[p].image_a, pairs[p].image_b),
                     std::max(pairs[p].image_a, pairs[p].image_b)};
  };
  std::stable_sort(order.begin(), order.end(),
                   [&key](size_t a, size_t b) { return key(a) < key(b); });
  for (size_t p : order) {
    const PairMatches& pm = pairs[p];
    if (pm.image_a < 0 || pm.image_b < 0 || pm.image_a == pm.image_b)
      throw InputError(Location{"", 0, "match pair " + std::to_string(p)},
                       "image indices must be distinct and non-negative (got " +
                           std::to_string(pm.image_a) + ", " + std::to_string(pm.image_b) + ")");
    for (const auto& [fa, fb] : pm.matches) {
      if (fa < 0 || fb < 0)
        throw InputError(Location{"", 0, "match pair " + std::to_string(p)},
                         "negative feature index");
      edges.push_back({id_of({pm.image_a, fa}), id_of({pm.image_b, fb})});
    }
  }

  DisjointSets sets(nodes.size());
  for (const Edge& e : edges) sets.Unite(e.a, e.b);

  // Group nodes and edges by component.
  std::unordered_map<size_t, std::vector<size_t>> members;
  for (size_t n = 0; n < nodes.size(); ++n) members[sets.Find(n)].push_back(n);
  std::unordered_map<size_t, std::vector<size_t>> component_edges;
  for (size_t e = 0; e < edges.size(); ++e) component_edges[sets.Find(edges[e].a)].push_back(e);
  stats.components = members.size();

  std::vector<Track> tracks;
  auto emit = [&](std::vector<FeatureRef> features) {
    if (static_cast<int>(features.size()) < options.min_track_length) {
      ++stats.dropped_short;
      return;
    }
    std::sort(features.begin(), features.end());
    tracks.push_back({std::move(features)});
  };

  // Deterministic order: components by their smallest node id.
  std::vector<size_t> roots;
  roots.reserve(members.size());
  for (auto& [root, m] : members) roots.push_back(root);
  std::sort(roots.begin(), roots.end(),
            [&](size_t a, size_t b) { return members[a].front() < members[b].front(); });

  for (size_t root : roots) {
    const std::vector<size_t>& m = members[root];
    std::map<int, int> per_image;
    bool conflict = false;
    for (size_t n : m) conflict |= ++per_image[nodes[n].image] > 1;
    if (!conflict) {
      std::vector<FeatureRef> f;
      for (size_t n : m) f.push_back(nodes[n]);
      emit(std::move(f));
      continue;
    }
    ++stats.conflicting;
    if (options.conflicts == ConflictPolicy::kDrop) {
      ++stats.dropped_conflicts;
      continue;
    }
    // Greedy re-union inside the component: each local set keeps the images it holds; a union
    // of two sets sharing an image is refused. Local node ids keep this linear in the size.
    std::unordered_map<size_t, size_t> local;
    for (size_t i = 0; i < m.size(); ++i) local[m[i]] = i;
    DisjointSets sub(m.size());
    std::vector<std::vector<int>> images(m.size());
    for (size_t i = 0; i < m.size(); ++i) images[i] = {nodes[m[i]].image};
    for (size_t e : component_edges[root]) {
      const size_t a = sub.Find(local[edges[e].a]), b = sub.Find(local[edges[e].b]);
      if (a == b) continue;
      std::vector<int> merged;
      std::set_union(images[a].begin(), images[a].end(), images[b].begin(), images[b].end(),
                     std::back_inserter(merged));
      if (merged.size() != images[a].size() + images[b].size()) continue;  // shared image
      const size_t r = sub.Unite(a, b);
      images[r] = std::move(merged);
      images[r == a ? b : a].clear();
    }
    std::map<size_t, std::vector<FeatureRef>> parts;
    for (size_t i = 0; i < m.size(); ++i) parts[sub.Find(i)].push_back(nodes[m[i]]);
    for (auto& [r, f] : parts) {
      const size_t before = tracks.size();
      emit(std::move(f));
      stats.split_tracks += tracks.size() - before;
    }
  }

  stats.tracks = tracks.size();
  size_t total = 0;
  for (const Track& t : tracks) total += t.features.size();
  stats.mean_track_length = tracks.empty() ? 0.0 : double(total) / double(tracks.size());
  if (stats_out) *stats_out = stats;
  return tracks;
}

}  // namespace aerotri::sfm
