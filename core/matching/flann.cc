#include "core/matching/flann.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/flann.hpp>

#include "core/matching/cpu_timer.h"
#include "core/util/error.h"

namespace aerotri::matching {
namespace {
cv::Mat ToFloat(const FeatureSet& f) {
  cv::Mat u8(static_cast<int>(f.size()), kDescriptorDim, CV_8U,
             const_cast<uint8_t*>(f.descriptors.data()));
  cv::Mat out;
  u8.convertTo(out, CV_32F);
  return out;
}
}  // namespace

struct FlannIndex::Impl {
  cv::Mat data;
  std::unique_ptr<cv::flann::Index> index;
  int checks = 128;
  size_t n = 0;
};

FlannIndex::FlannIndex(const FeatureSet& features, MatcherKind kind, const FlannOptions& o)
    : impl_(std::make_unique<Impl>()) {
  const double t = ThreadCpuSeconds();
  impl_->n = features.size();
  impl_->checks = o.checks;
  if (features.size() < 2) return;  // nothing to index: every query fails the tests
  impl_->data = ToFloat(features);
  std::unique_ptr<cv::flann::IndexParams> params;
  switch (kind) {
    case MatcherKind::kFlannKdTree:
      params = std::make_unique<cv::flann::KDTreeIndexParams>(o.kdtree_trees);
      break;
    case MatcherKind::kFlannKMeans:
      params =
          std::make_unique<cv::flann::KMeansIndexParams>(o.kmeans_branching, o.kmeans_iterations);
      break;
    case MatcherKind::kFlannAuto:
      params = std::make_unique<cv::flann::AutotunedIndexParams>(
          static_cast<float>(o.target_precision), 0.01f, 0.f,
          static_cast<float>(o.autotune_sample_fraction));
      break;
    default:
      throw InternalError("FlannIndex: not a FLANN matcher");
  }
  {
    // The randomized builds draw from cv::theRNG() (per thread, so its state depends on which
    // indices this thread built before) and from std::rand() (shared by all threads, through
    // std::random_shuffle). Each build starts both from one fixed seed, one build at a time, so
    // an index depends only on its descriptors, not on the thread count or the scheduling.
    static std::mutex build_mutex;
    std::lock_guard lock(build_mutex);
    const cv::RNG saved = cv::theRNG();
    constexpr unsigned kSeed = 20240611u;
    cvflann::seed_random(kSeed);
    std::srand(kSeed);
    impl_->index = std::make_unique<cv::flann::Index>(impl_->data, *params, cvflann::FLANN_DIST_L2);
    cv::theRNG() = saved;
  }
  build_s_ = (ThreadCpuSeconds() - t);
}

FlannIndex::~FlannIndex() = default;

void FlannIndex::Search2(const FeatureSet& queries, std::vector<NearestTwo>* out,
                         std::vector<uint32_t>* best_index) const {
  out->assign(queries.size(), NearestTwo{});
  best_index->assign(queries.size(), 0);
  if (!impl_->index || queries.size() == 0) return;
  const cv::Mat q = ToFloat(queries);
  cv::Mat idx(q.rows, 2, CV_32S), dist(q.rows, 2, CV_32F);
  impl_->index->knnSearch(q, idx, dist, 2, cv::flann::SearchParams(impl_->checks));
  for (int i = 0; i < q.rows; ++i) {
    const int i0 = idx.at<int>(i, 0), i1 = idx.at<int>(i, 1);
    if (i0 < 0 || i0 >= static_cast<int>(impl_->n)) continue;
    NearestTwo& n = (*out)[i];
    n.best = 0;
    n.best_sq = static_cast<int>(std::lround(dist.at<float>(i, 0)));
    n.second_sq = (i1 >= 0 && i1 < static_cast<int>(impl_->n))
                      ? static_cast<int>(std::lround(dist.at<float>(i, 1)))
                      : INT_MAX;
    (*best_index)[i] = static_cast<uint32_t>(i0);
  }
}

PairResult MatchPairFlann(const MatchImage& a, const MatchImage& b, const FlannIndex& b_index,
                          MatcherKind kind, const MatchingOptions& o) {
  PairResult r;
  r.matches.image1 = a.name;
  r.matches.image2 = b.name;
  r.matches.method = MatcherName(kind);
  const DescriptorTests tests(o.descriptor);
  double t = ThreadCpuSeconds();
  std::vector<NearestTwo> nn;
  std::vector<uint32_t> best;
  b_index.Search2(a.features, &nn, &best);
  struct Found {
    FeatureMatch m;
    int sq;
  };
  std::vector<Found> found;
  for (uint32_t i = 0; i < nn.size(); ++i)
    if (tests.Pass(nn[i])) found.push_back({{i, best[i]}, nn[i].best_sq});
  std::sort(found.begin(), found.end(), [](const Found& x, const Found& y) {
    return x.m.index2 != y.m.index2 ? x.m.index2 < y.m.index2 : x.sq < y.sq;
  });
  std::vector<FeatureMatch> all;
  for (size_t k = 0; k < found.size(); ++k)
    if (k == 0 || found[k].m.index2 != found[k - 1].m.index2) all.push_back(found[k].m);
  r.matching_s = (ThreadCpuSeconds() - t);
  r.correspondences_all = all.size();
  t = ThreadCpuSeconds();
  std::vector<Eigen::Vector2d> x1, x2;
  for (const auto& m : all) {
    x1.push_back(a.points[m.index1].cast<double>());
    x2.push_back(b.points[m.index2].cast<double>());
  }
  const FundamentalResult f = EstimateFundamental(x1, x2, o.verification);
  r.verification_s = (ThreadCpuSeconds() - t);
  if (!f.ok) {
    r.failure = "verification: " + std::to_string(f.num_inliers) + " inliers of " +
                std::to_string(all.size());
    return r;
  }
  for (size_t k = 0; k < all.size(); ++k)
    if (f.inliers[k]) r.matches.matches.push_back(all[k]);
  r.matches.verified = true;
  std::array<double, 9> F{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) F[3 * i + j] = f.F(i, j);
  r.matches.fundamental = F;
  r.correspondences_verified = r.matches.matches.size();
  r.ok = true;
  return r;
}

}  // namespace aerotri::matching
