// Matching stage driver: one matcher over many pairs, in parallel, with statistics.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/matching/cpu_timer.h"
#include "core/matching/flann.h"
#include "core/matching/matcher.h"
#include "core/matching/reconstructing.h"
#include "core/matching/stage.h"
#include "core/sfm/tracks.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::matching {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return -1;
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  double med = v[m];
  if (v.size() % 2 == 0) med = 0.5 * (med + *std::max_element(v.begin(), v.begin() + m));
  return med;
}

bool IsFlann(MatcherKind k) {
  return k == MatcherKind::kFlannKdTree || k == MatcherKind::kFlannKMeans ||
         k == MatcherKind::kFlannAuto;
}

}  // namespace

const char* MatcherName(MatcherKind kind) {
  switch (kind) {
    case MatcherKind::kFlannKdTree:
      return "flann-kdtree";
    case MatcherKind::kFlannKMeans:
      return "flann-kmeans";
    case MatcherKind::kFlannAuto:
      return "flann-auto";
    case MatcherKind::kHomography:
      return "homography";
    case MatcherKind::kDem:
      return "dem";
    case MatcherKind::kReconstructing:
      return "reconstructing";
  }
  return "?";
}

std::optional<MatcherKind> ParseMatcher(const std::string& name) {
  if (name == "flann") return MatcherKind::kFlannKdTree;
  for (auto k : kMatcherKinds)
    if (name == MatcherName(k)) return k;
  return std::nullopt;
}

std::vector<std::string> MatcherNames() {
  std::vector<std::string> out;
  for (auto k : kMatcherKinds) out.push_back(MatcherName(k));
  return out;
}

std::string MatcherNameList() {
  std::string out;
  for (const std::string& n : MatcherNames()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::vector<std::string> MatchingOptions::Check() const {
  std::vector<std::string> p = descriptor.Check();
  for (auto& s : verification.Check()) p.push_back(s);
  auto positive = [&p](const char* field, double v) {
    if (!(v > 0)) {
      std::ostringstream s;
      s << field << " must be positive (got " << v << ")";
      p.push_back(s.str());
    }
  };
  positive("primary_radius_px", primary_radius_px);
  positive("secondary_radius_px", secondary_radius_px);
  positive("reconstructing_primary_radius_px", reconstructing_primary_radius_px);
  positive("epipolar_band_px", epipolar_band_px);
  positive("primary_count", primary_count);
  positive("bucket_cols", bucket_cols);
  positive("bucket_rows", bucket_rows);
  positive("coarse_threshold_px", coarse_threshold_px);
  positive("refinement.reprojection_sigma_px", refinement.reprojection_sigma_px);
  positive("refinement.huber_px", refinement.huber_px);
  positive("refinement.position_sigma_m", refinement.position_sigma_m);
  positive("refinement.rotation_sigma_deg", refinement.rotation_sigma_deg);
  positive("refinement.scene_sigma_m", refinement.scene_sigma_m);
  positive("refinement.correction_cols", refinement.correction_cols);
  positive("refinement.correction_rows", refinement.correction_rows);
  if (refinement.correction_neighbours < 0)
    p.push_back("refinement.correction_neighbours must be >= 0");
  if (!(refinement.correction_min_angle_deg >= 0 && refinement.correction_min_angle_deg < 90))
    p.push_back("refinement.correction_min_angle_deg must be in [0, 90)");
  positive("flann.checks", flann.checks);
  positive("flann.kdtree_trees", flann.kdtree_trees);
  if (min_primary_matches < 8) p.push_back("min_primary_matches must be >= 8");
  if (num_threads < 0 || num_threads > 256)
    p.push_back("num_threads must be in [0, 256] (got " + std::to_string(num_threads) + ")");
  return p;
}

MatchingRun MatchPairs(const std::vector<MatchImage>& images,
                       const std::vector<std::pair<int, int>>& pairs, MatcherKind kind,
                       const SceneModel* scene, double plane_height, const MatchingOptions& o,
                       Progress& progress) {
  if (kind == MatcherKind::kReconstructing) {
    const auto problems = o.Check();
    if (!problems.empty()) throw InputError("matching settings: " + problems.front());
    if (!scene)
      throw InputError(std::string("matching: the ") + MatcherName(kind) +
                       " matcher needs a scene (DEM or ground plane)");
    return MatchReconstructing(images, pairs, *scene, o, progress).run;
  }
  const auto t0 = std::chrono::steady_clock::now();
  MatchingRun run;
  double setup_s = 0;
  run.pairs = MatchPairList(images, pairs, kind, scene, plane_height, o, progress, {}, &setup_s);
  run.statistics = SummarizePairs(images, pairs, kind, run.pairs, setup_s);
  run.statistics.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

std::vector<PairResult> MatchPairList(const std::vector<MatchImage>& images,
                                      const std::vector<std::pair<int, int>>& pairs,
                                      MatcherKind kind, const SceneModel* scene,
                                      double plane_height, const MatchingOptions& o,
                                      Progress& progress, const std::vector<size_t>& seed_index,
                                      double* setup_s) {
  const auto problems = o.Check();
  if (!problems.empty()) throw InputError("matching settings: " + problems.front());
  if (kind == MatcherKind::kReconstructing)
    throw InternalError("MatchPairList: the reconstructing matcher is not pairwise");
  if (kind == MatcherKind::kDem && !scene)
    throw InputError(std::string("matching: the ") + MatcherName(kind) +
                     " matcher needs a scene (DEM or ground plane)");
  if (!seed_index.empty() && seed_index.size() != pairs.size())
    throw InternalError("MatchPairList: one seed index per pair");
  for (const auto& [i, j] : pairs)
    if (i < 0 || j < 0 || i >= static_cast<int>(images.size()) ||
        j >= static_cast<int>(images.size()) || i == j)
      throw InputError("matching: invalid image pair (" + std::to_string(i) + ", " +
                       std::to_string(j) + ")");
  std::vector<PairResult> results(pairs.size());

  // FLANN: one index per image that appears as the second image of a pair, built lazily.
  std::vector<std::unique_ptr<FlannIndex>> indices(images.size());
  std::vector<std::once_flag> built(images.size());
  std::atomic<double> index_seconds{0};
  // DEM matcher: measured-pose back-projections per first image, computed once.
  std::vector<std::vector<std::optional<Eigen::Vector3d>>> backprojected(images.size());
  std::vector<std::once_flag> projected(images.size());
  auto add_seconds = [&index_seconds](double dt) {
    double cur = index_seconds.load();
    while (!index_seconds.compare_exchange_weak(cur, cur + dt)) {
    }
  };

  std::atomic<size_t> next{0}, done{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      const size_t p = next++;
      if (p >= pairs.size()) return;
      try {
        progress.ThrowIfCancelled();
        const auto [i, j] = pairs[p];
        const uint64_t seed = o.seed * 1000003ull + (seed_index.empty() ? p : seed_index[p]);
        if (IsFlann(kind)) {
          std::call_once(built[j], [&, j = j] {
            indices[j] = std::make_unique<FlannIndex>(images[j].features, kind, o.flann);
            double cur = index_seconds.load();
            while (!index_seconds.compare_exchange_weak(cur, cur + indices[j]->build_seconds())) {
            }
          });
          results[p] = MatchPairFlann(images[i], images[j], *indices[j], kind, o);
        } else if (kind == MatcherKind::kHomography) {
          results[p] = MatchPairHomography(images[i], images[j], plane_height, o, seed);
        } else {
          std::call_once(projected[i], [&, i = i] {
            const double t = ThreadCpuSeconds();
            backprojected[i] = BackProjectAll(images[i], *scene);
            add_seconds(ThreadCpuSeconds() - t);
          });
          results[p] = MatchPairDem(images[i], images[j], *scene, o, seed, &backprojected[i]);
        }
        const size_t n = ++done;
        progress.Report(
            static_cast<double>(n) / pairs.size(),
            std::string(MatcherName(kind)) + ": " + images[i].name + " - " + images[j].name);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = pairs.size();
        return;
      }
    }
  };
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const size_t nthreads =
      std::min<size_t>(pairs.size(), o.num_threads > 0 ? static_cast<size_t>(o.num_threads) : hw);
  std::vector<std::thread> threads;
  for (size_t t = 1; t < nthreads; ++t) threads.emplace_back(worker);
  if (nthreads > 0) worker();
  for (auto& th : threads) th.join();
  if (error) std::rethrow_exception(error);
  if (setup_s) *setup_s = index_seconds.load();
  return results;
}

MatchingStatistics SummarizePairs(const std::vector<MatchImage>& images,
                                  const std::vector<std::pair<int, int>>& pairs, MatcherKind kind,
                                  const std::vector<PairResult>& results, double setup_s) {
  if (results.size() != pairs.size()) throw InternalError("SummarizePairs: one result per pair");
  MatchingStatistics s;
  s.method = MatcherName(kind);
  s.pairs = pairs.size();
  // FLANN index builds and DEM back-projections (once per image) are part of matching.
  s.matching_s = setup_s;
  std::vector<double> before, after;
  std::vector<sfm::PairMatches> for_tracks;
  for (size_t p = 0; p < pairs.size(); ++p) {
    const PairResult& r = results[p];
    s.matching_s += r.matching_s;
    s.adjustment_s += r.adjustment_s;
    s.verification_s += r.verification_s;
    s.correspondences_all += r.correspondences_all;
    s.correspondences_verified += r.correspondences_verified;
    if (r.ok) ++s.pairs_verified;
    before.insert(before.end(), r.error_before_px.begin(), r.error_before_px.end());
    after.insert(after.end(), r.error_after_px.begin(), r.error_after_px.end());
    if (!r.ok && !r.failure.empty())
      LogInfo(std::string(MatcherName(kind)) + ": pair " + images[pairs[p].first].name + " - " +
              images[pairs[p].second].name + " not verified (" + r.failure + ")");
    if (r.ok) {
      sfm::PairMatches pm;
      pm.image_a = pairs[p].first;
      pm.image_b = pairs[p].second;
      for (const auto& m : r.matches.matches)
        pm.matches.emplace_back(static_cast<int>(m.index1), static_cast<int>(m.index2));
      for_tracks.push_back(std::move(pm));
    }
  }
  s.prediction_before_median_px = Median(before);
  s.prediction_after_median_px = Median(after);
  if (!for_tracks.empty()) {
    sfm::TrackStats ts;
    sfm::BuildTracks(for_tracks, sfm::TrackOptions{}, &ts);
    s.tracks = ts.tracks;
    s.mean_observations_per_point = ts.mean_track_length;
  }
  return s;
}

}  // namespace aerotri::matching
