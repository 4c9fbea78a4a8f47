#pragma once
// Multi-view tracks from pairwise feature matches.
//
// A track is the set of features (image, feature index) that show the same scene point. Tracks
// are the connected components of the match graph (union-find over all pairwise matches). A
// component that holds two different features of one image is inconsistent (a wrong match
// somewhere on the chain); it is either dropped or split into consistent sub-tracks by
// re-uniting its matches greedily, refusing any union that would put two features of one image
// into one track.
//
// The result depends only on the set of pairs, not on the order they are passed in: pairs are
// processed by (smaller image index, larger image index), pairs of the same images in input
// order, and matches within a pair in their own order. (The workspace returns pairs in
// database-id order, which depends on the order images were first written; the greedy split
// must not.)

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace aerotri::sfm {

// One feature: image index into the project's image list, feature index within that image.
struct FeatureRef {
  int image = -1;
  int feature = -1;
  friend bool operator==(const FeatureRef&, const FeatureRef&) = default;
  friend auto operator<=>(const FeatureRef&, const FeatureRef&) = default;
};

// Verified matches between two images: pairs (feature in image_a, feature in image_b).
struct PairMatches {
  int image_a = -1;
  int image_b = -1;
  std::vector<std::pair<int, int>> matches;
};

struct Track {
  std::vector<FeatureRef> features;  // sorted by image; at most one feature per image
};

enum class ConflictPolicy {
  kDrop,   // discard every inconsistent component
  kSplit,  // split it into consistent sub-tracks (greedy re-union)
};

struct TrackOptions {
  ConflictPolicy conflicts = ConflictPolicy::kSplit;  // what to do with inconsistent components
  int min_track_length = 2;                           // features (= images) per track, >= 2

  std::vector<std::string> Check() const;
};

struct TrackStats {
  size_t components = 0;         // connected components of the match graph
  size_t conflicting = 0;        // components with two features of one image
  size_t dropped_conflicts = 0;  // conflicting components dropped (kDrop)
  size_t split_tracks = 0;       // consistent tracks produced from conflicting components
  size_t dropped_short = 0;      // tracks shorter than min_track_length
  size_t tracks = 0;             // tracks returned
  double mean_track_length = 0;  // features per returned track
};

// Throws InputError when a match names a negative image or feature index or an image pair
// with image_a == image_b.
std::vector<Track> BuildTracks(const std::vector<PairMatches>& pairs, const TrackOptions& options,
                               TrackStats* stats = nullptr);

}  // namespace aerotri::sfm
