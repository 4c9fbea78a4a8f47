#pragma once
// The baseline: approximate nearest neighbours with FLANN (through cv::flann), every feature of
// image 1 against an index of image 2, with the same descriptor tests and verification as the
// guided matchers.
//
// Index kinds: randomized kd-trees (FLANN KDTreeIndexParams, `kdtree_trees` trees),
// hierarchical k-means (KMeansIndexParams) and FLANN's auto-tuned index, which searches the
// algorithm and parameters reaching `target_precision` on a sample of the descriptors (slow to
// build; used once per image). Descriptors are indexed as float copies of the stored uint8
// values, so FLANN's squared L2 distances are on the same integer scale as the guided matchers'.
//
// Thread safety: a built FlannIndex may be queried from several threads (cv::flann::Index
// knnSearch is const and reentrant).

#include <memory>

#include "core/matching/matcher.h"

namespace aerotri::matching {

class FlannIndex {
 public:
  FlannIndex(const FeatureSet& features, MatcherKind kind, const FlannOptions& options);
  ~FlannIndex();
  FlannIndex(const FlannIndex&) = delete;
  FlannIndex& operator=(const FlannIndex&) = delete;

  // For each query descriptor: the two nearest (index, squared uint8 distance).
  void Search2(const FeatureSet& queries, std::vector<NearestTwo>* out,
               std::vector<uint32_t>* best_index) const;
  double build_seconds() const { return build_s_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double build_s_ = 0;
};

// Matches a against b's index (built for b). Timings exclude the index build.
PairResult MatchPairFlann(const MatchImage& a, const MatchImage& b, const FlannIndex& b_index,
                          MatcherKind kind, const MatchingOptions& options);

}  // namespace aerotri::matching
