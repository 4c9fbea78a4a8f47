#include "core/matching/reconstructing.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>

#include "core/matching/bucketing.h"
#include "core/matching/cpu_timer.h"
#include "core/matching/refine.h"
#include "core/sfm/triangulation.h"
#include "core/util/error.h"

namespace aerotri::matching {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct ScenePoint {
  Eigen::Vector3d X;
  std::vector<std::pair<int, uint32_t>> obs;  // (image, feature)
};

std::vector<int> VisitingOrder(size_t n, const std::vector<std::pair<int, int>>& pairs) {
  std::vector<std::vector<int>> adj(n);
  for (auto [i, j] : pairs) {
    adj[i].push_back(j);
    adj[j].push_back(i);
  }
  std::vector<int> order;
  std::vector<uint8_t> visited(n, 0);
  std::vector<int> links(n, 0);  // pairs to visited images
  while (order.size() < n) {
    int best = -1;
    for (int i = 0; i < static_cast<int>(n); ++i) {
      if (visited[i]) continue;
      // Prefer images linked to the visited set; among the first (or a new component), the
      // one with most pairs.
      auto key = [&](int k) { return std::make_pair(links[k], static_cast<int>(adj[k].size())); };
      if (best < 0 || key(i) > key(best)) best = i;
    }
    visited[best] = 1;
    order.push_back(best);
    for (int k : adj[best]) ++links[k];
  }
  return order;
}

}  // namespace

ReconstructingRun MatchReconstructing(const std::vector<MatchImage>& images,
                                      const std::vector<std::pair<int, int>>& pairs,
                                      const SceneModel& scene, const MatchingOptions& o,
                                      Progress& progress) {
  const auto problems = o.Check();
  if (!problems.empty()) throw InputError("matching settings: " + problems.front());
  for (const auto& [i, j] : pairs)
    if (i < 0 || j < 0 || i >= static_cast<int>(images.size()) ||
        j >= static_cast<int>(images.size()) || i == j)
      throw InputError("matching: invalid image pair (" + std::to_string(i) + ", " +
                       std::to_string(j) + ")");
  const auto t0 = Clock::now();
  ReconstructingRun out;
  MatchingStatistics& s = out.run.statistics;
  s.method = "reconstructing";
  s.pairs = pairs.size();
  const DescriptorTests tests(o.descriptor);
  out.order = VisitingOrder(images.size(), pairs);
  out.refined.resize(images.size());
  for (size_t i = 0; i < images.size(); ++i) out.refined[i] = images[i].pose;
  std::vector<uint8_t> done(images.size(), 0);
  std::vector<ScenePoint> points;
  FeatureSet point_desc;  // descriptor per point: its latest observation's
  std::vector<double> before, after;
  std::map<std::pair<int, int>, PairResult> per_pair;
  // Camera groups: members per group, and per image its matched (point, feature) observations
  // (the group adjustment uses those of the members visited before).
  std::map<int, std::vector<int>> group_members;
  for (size_t i = 0; i < images.size(); ++i)
    if (images[i].group >= 0) group_members[images[i].group].push_back(static_cast<int>(i));
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> matched_obs(images.size());

  auto seed_points = [&](int j, const std::vector<uint8_t>& matched) {
    const MatchImage& im = images[j];
    // Each ray's height-field iteration starts at the previous hit's height (BackProjectAll).
    Eigen::Vector3d start(0, 0, std::numeric_limits<double>::quiet_NaN());
    for (uint32_t f = 0; f < im.features.size(); ++f) {
      if (matched[f]) continue;
      const Eigen::Vector3d ray =
          UndistortedPixelRay(im.K_inv, out.refined[j], im.points[f].cast<double>());
      const auto X = IntersectNear(scene, out.refined[j].C, ray, start);
      if (!X) continue;
      start = *X;
      points.push_back({*X, {{j, f}}});
      point_desc.Add(im.features.keypoints[f], im.features.Descriptor(f));
    }
  };

  for (size_t step = 0; step < out.order.size(); ++step) {
    progress.ThrowIfCancelled();
    const int j = out.order[step];
    const MatchImage& im = images[j];
    std::vector<uint8_t> matched(im.features.size(), 0);
    if (step == 0) {
      seed_points(j, matched);
      done[j] = 1;
      continue;
    }
    double t = ThreadCpuSeconds();
    // 1. Predict visible points with the current pose: the measured one, or the pose its camera
    // group was moved to by the adjustment of a member visited before.
    const Pose current = out.refined[j];
    std::vector<Eigen::Vector2f> pred_pos(points.size(), Eigen::Vector2f::Zero());
    std::vector<float> priority(points.size(), 0);
    std::vector<uint32_t> cand;
    for (uint32_t p = 0; p < points.size(); ++p) {
      const auto x = ProjectUndistorted(im.K, current, points[p].X);
      if (!x || !im.Contains(*x)) continue;
      pred_pos[p] = x->cast<float>();
      priority[p] = static_cast<float>(points[p].obs.size());
      cand.push_back(p);
    }
    // 2. Primary set by bucketing, preferring points with more observations.
    BucketGrid grid{Eigen::AlignedBox2f(
                        Eigen::Vector2f(-0.5f, -0.5f),
                        Eigen::Vector2f(im.intrinsics.width - 0.5f, im.intrinsics.height - 0.5f)),
                    o.bucket_cols, o.bucket_rows};
    const auto drawn = SelectByBuckets(pred_pos, cand, grid, static_cast<size_t>(o.primary_count),
                                       o.seed * 7919 + step, &priority);
    std::vector<WindowQuery> q;
    for (uint32_t p : drawn) q.push_back({p, pred_pos[p].cast<double>()});
    const auto primary = MatchQueriesInWindows(point_desc, q, nullptr, im,
                                               o.reconstructing_primary_radius_px, 0, tests);
    s.matching_s += (ThreadCpuSeconds() - t);
    // 3. Adjustment of the current camera, or of its whole camera group as one rigid body
    // (this image's primary matches + the matched observations of the members visited
    // before; the members' relative poses are the measured ones).
    t = ThreadCpuSeconds();
    std::vector<Eigen::Vector2d> xs;
    std::vector<Eigen::Vector3d> Xs;
    for (const auto& m : primary) {
      xs.push_back(im.points[m.index2].cast<double>());
      Xs.push_back(points[m.index1].X);
    }
    Pose refined = current;
    if (primary.size() >= static_cast<size_t>(o.min_primary_matches)) {
      if (im.group < 0) {
        const auto r = RefineSinglePose(im.K, im.pose, xs, Xs, o.refinement);
        if (r.ok) refined = r.pose1;
      } else {
        const std::vector<int>& ids = group_members[im.group];
        std::vector<GroupMember> members(ids.size());
        for (size_t k = 0; k < ids.size(); ++k) {
          const int g = ids[k];
          members[k].K = images[g].K;
          members[k].pose = images[g].pose;
          if (g == j) {
            members[k].x = xs;
            members[k].X = Xs;
          } else if (done[g]) {
            for (const auto& [p, f] : matched_obs[g]) {
              members[k].x.push_back(images[g].points[f].cast<double>());
              members[k].X.push_back(points[p].X);
            }
          }
        }
        const auto r = RefineGroupPoses(members, o.refinement);
        if (r.ok)
          for (size_t k = 0; k < ids.size(); ++k) {
            out.refined[ids[k]] = r.poses[k];
            if (ids[k] == j) refined = r.poses[k];
          }
      }
    }
    out.refined[j] = refined;
    s.adjustment_s += (ThreadCpuSeconds() - t);
    // 4. Secondary set with the refined pose and the epipolar band to the first view.
    t = ThreadCpuSeconds();
    std::vector<uint8_t> in_primary(points.size(), 0);
    for (const auto& m : primary) in_primary[m.index1] = 1;
    std::map<int, Eigen::Matrix3d> F_to;  // F from image i to j with current poses
    std::vector<WindowQuery> sq;
    std::vector<Eigen::Vector3d> lines;
    std::vector<Eigen::Vector2d> pred_before;
    for (uint32_t p : cand) {
      if (in_primary[p]) continue;
      const auto x = ProjectUndistorted(im.K, refined, points[p].X);
      if (!x || !im.Contains(*x)) continue;
      const auto [i, f] = points[p].obs.front();
      auto it = F_to.find(i);
      if (it == F_to.end())
        it = F_to.emplace(i, FundamentalFromPoses(images[i].intrinsics, out.refined[i],
                                                  im.intrinsics, refined))
                 .first;
      Eigen::Vector3d l = it->second * images[i].points[f].cast<double>().homogeneous();
      const double n = std::hypot(l.x(), l.y());
      if (!(n > 0)) continue;
      sq.push_back({p, *x});
      lines.push_back(l / n);
    }
    const auto secondary = MatchQueriesInWindows(point_desc, sq, &lines, im, o.secondary_radius_px,
                                                 o.epipolar_band_px, tests);
    s.matching_s += (ThreadCpuSeconds() - t);
    // 5. Verification per source image.
    t = ThreadCpuSeconds();
    std::vector<FeatureMatch> all = primary;
    {
      std::vector<uint8_t> used(im.features.size(), 0);
      for (const auto& m : primary) used[m.index2] = 1;
      for (const auto& m : secondary)
        if (!used[m.index2]) {
          used[m.index2] = 1;
          all.push_back(m);
        }
    }
    std::map<int, std::vector<size_t>> by_source;
    for (size_t k = 0; k < all.size(); ++k)
      by_source[points[all[k].index1].obs.front().first].push_back(k);
    std::vector<uint8_t> ok(all.size(), 0);
    for (const auto& [i, ks] : by_source) {
      std::vector<Eigen::Vector2d> x1, x2;
      for (size_t k : ks) {
        x1.push_back(images[i].points[points[all[k].index1].obs.front().second].cast<double>());
        x2.push_back(im.points[all[k].index2].cast<double>());
      }
      const FundamentalResult f = EstimateFundamental(x1, x2, o.verification);
      PairResult& pr = per_pair[{i, j}];
      pr.matches.image1 = images[i].name;
      pr.matches.image2 = im.name;
      pr.matches.method = "reconstructing";
      pr.correspondences_all += ks.size();
      if (!f.ok) continue;
      for (size_t n = 0; n < ks.size(); ++n)
        if (f.inliers[n]) {
          ok[ks[n]] = 1;
          pr.matches.matches.push_back(
              {points[all[ks[n]].index1].obs.front().second, all[ks[n]].index2});
        }
      pr.ok = true;
      pr.matches.verified = true;
      pr.correspondences_verified = pr.matches.matches.size();
    }
    s.verification_s += (ThreadCpuSeconds() - t);
    for (size_t k = primary.size(); k < all.size(); ++k) {
      if (!ok[k]) continue;
      const Eigen::Vector2d y = im.points[all[k].index2].cast<double>();
      if (const auto x0 = ProjectUndistorted(im.K, im.pose, points[all[k].index1].X))
        before.push_back((*x0 - y).norm());
      if (const auto x1 = ProjectUndistorted(im.K, refined, points[all[k].index1].X))
        after.push_back((*x1 - y).norm());
    }
    // 6. Update the points; new points from the unmatched features.
    t = ThreadCpuSeconds();
    for (size_t k = 0; k < all.size(); ++k) {
      if (!ok[k]) continue;
      ScenePoint& pt = points[all[k].index1];
      pt.obs.emplace_back(j, all[k].index2);
      matched_obs[j].emplace_back(all[k].index1, all[k].index2);
      matched[all[k].index2] = 1;
      std::copy(im.features.Descriptor(all[k].index2),
                im.features.Descriptor(all[k].index2) + kDescriptorDim,
                point_desc.Descriptor(all[k].index1));
      std::vector<sfm::ViewObservation> views;
      for (const auto& [v, f] : pt.obs) {
        const auto& kp = images[v].features.keypoints[f];
        views.push_back({&images[v].intrinsics, &out.refined[v], Eigen::Vector2d(kp.x, kp.y)});
      }
      sfm::TriangulationOptions to;
      to.min_angle_deg = 1.0;
      to.max_reprojection_px = 4.0;
      const auto tp = sfm::TriangulatePoint(views, to);
      if (tp.ok()) pt.X = tp.X;
    }
    s.adjustment_s += (ThreadCpuSeconds() - t);
    seed_points(j, matched);
    done[j] = 1;
    progress.Report(static_cast<double>(step + 1) / out.order.size(), "reconstructing: " + im.name);
  }
  // Single-view points are removed; the rest are the tracks.
  size_t observations = 0;
  for (const ScenePoint& pt : points) {
    if (pt.obs.size() < 2) continue;
    out.tracks.emplace_back();
    for (const auto& [v, f] : pt.obs) out.tracks.back().emplace_back(v, f);
    observations += pt.obs.size();
  }
  for (auto& [key, pr] : per_pair) {
    s.correspondences_all += pr.correspondences_all;
    s.correspondences_verified += pr.correspondences_verified;
    if (pr.ok) ++s.pairs_verified;
    out.run.pairs.push_back(std::move(pr));
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return -1.0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  s.prediction_before_median_px = median(before);
  s.prediction_after_median_px = median(after);
  s.tracks = out.tracks.size();
  s.mean_observations_per_point =
      out.tracks.empty() ? 0.0 : static_cast<double>(observations) / out.tracks.size();
  s.wall_s = Since(t0);
  return out;
}

}  // namespace aerotri::matching
