#include "core/distributed/executor.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "core/distributed/wire.h"
#include "core/matching/stage.h"
#include "core/pipeline/scene.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::distributed {
namespace {

enum class TaskKind : uint8_t { kFeatures = 1, kMatching = 2 };

constexpr auto kPoll = std::chrono::milliseconds(1);

// ---- wire formats ----------------------------------------------------------------------------

void PutFeatures(ByteWriter& w, const FeatureSet& f) {
  w.PutVector(f.keypoints);
  w.PutVector(f.descriptors);
}

FeatureSet GetFeatures(ByteReader& r) {
  FeatureSet f;
  f.keypoints = r.GetVector<Keypoint>();
  f.descriptors = r.GetVector<uint8_t>();
  if (f.descriptors.size() != f.keypoints.size() * kDescriptorDim)
    throw InternalError("distributed: descriptors do not match the keypoints");
  return f;
}

void PutPose(ByteWriter& w, const Pose& p) {
  for (int i = 0; i < 3; ++i) w.Put(p.C[i]);
  for (int i = 0; i < 9; ++i) w.Put(p.R_cam_from_world.data()[i]);
}

Pose GetPose(ByteReader& r) {
  Pose p;
  for (int i = 0; i < 3; ++i) p.C[i] = r.Get<double>();
  for (int i = 0; i < 9; ++i) p.R_cam_from_world.data()[i] = r.Get<double>();
  return p;
}

void PutPairResult(ByteWriter& w, const matching::PairResult& r) {
  w.PutString(r.matches.image1);
  w.PutString(r.matches.image2);
  w.PutString(r.matches.method);
  w.PutVector(r.matches.matches);
  w.Put<uint8_t>(r.matches.verified);
  w.Put<uint8_t>(r.matches.fundamental.has_value());
  if (r.matches.fundamental) w.Put(*r.matches.fundamental);
  w.Put<uint8_t>(r.ok);
  w.PutString(r.failure);
  w.Put<uint64_t>(r.correspondences_all);
  w.Put<uint64_t>(r.correspondences_verified);
  w.Put<uint64_t>(r.primary_matches);
  w.Put(r.matching_s);
  w.Put(r.adjustment_s);
  w.Put(r.verification_s);
  w.PutVector(r.error_before_px);
  w.PutVector(r.error_after_px);
  PutPose(w, r.refined1);
  PutPose(w, r.refined2);
}

matching::PairResult GetPairResult(ByteReader& rd) {
  matching::PairResult r;
  r.matches.image1 = rd.GetString();
  r.matches.image2 = rd.GetString();
  r.matches.method = rd.GetString();
  r.matches.matches = rd.GetVector<FeatureMatch>();
  r.matches.verified = rd.Get<uint8_t>() != 0;
  if (rd.Get<uint8_t>()) r.matches.fundamental = rd.Get<std::array<double, 9>>();
  r.ok = rd.Get<uint8_t>() != 0;
  r.failure = rd.GetString();
  r.correspondences_all = rd.Get<uint64_t>();
  r.correspondences_verified = rd.Get<uint64_t>();
  r.primary_matches = rd.Get<uint64_t>();
  r.matching_s = rd.Get<double>();
  r.adjustment_s = rd.Get<double>();
  r.verification_s = rd.Get<double>();
  r.error_before_px = rd.GetVector<double>();
  r.error_after_px = rd.GetVector<double>();
  r.refined1 = GetPose(rd);
  r.refined2 = GetPose(rd);
  return r;
}

std::vector<uint8_t> TextBytes(const std::string& s) {
  ByteWriter w;
  w.PutString(s);
  return std::move(w.bytes());
}

std::string BytesText(const std::vector<uint8_t>& b) {
  ByteReader r(b);
  return r.GetString();
}

// ---- rank 0: one task spread over the ranks --------------------------------------------------

// Runs `local` (rank 0's share) on a thread while this thread receives the workers' results
// (on_result) and calls on_idle between messages, until every busy worker said kTagDone and the
// local share ended. A worker's error, an exception of the local share or of on_result /
// on_idle, or cancellation: the busy workers are told to stop, waited for, and the first error
// is rethrown (a worker's before rank 0's own Cancelled, which it caused).
void Gather(Session& session, std::vector<char> busy, const std::function<void(Progress&)>& local,
            Progress& progress, const std::function<void(const Message&)>& on_result,
            const std::function<void()>& on_idle) {
  Progress local_progress;  // silent; cancelled with the stage
  std::atomic<bool> local_done{false};
  std::exception_ptr local_error;
  std::thread thread([&] {
    try {
      local(local_progress);
    } catch (const InputError& e) {
      local_error = std::make_exception_ptr(InputError(session.Describe(0) + ": " + e.what()));
    } catch (...) {
      local_error = std::current_exception();
    }
    local_done = true;
  });
  std::exception_ptr failure;
  auto fail = [&failure] {
    if (!failure) failure = std::current_exception();
  };
  bool cancel_sent = false;
  auto count_busy = [&busy] { return std::count(busy.begin(), busy.end(), 1); };
  while (!local_done || count_busy() > 0) {
    auto m = session.TryReceive();
    if (m) {
      try {
        switch (m->tag) {
          case kTagResult:
            if (!failure && busy[m->source]) on_result(*m);
            break;
          case kTagDone:
            busy[m->source] = 0;
            break;
          case kTagError:
            busy[m->source] = 0;
            throw InputError(BytesText(m->bytes));
          case kTagBye:
            session.MarkGone(m->source);
            if (busy[m->source]) {
              busy[m->source] = 0;
              throw InputError(session.Describe(m->source) + " left the job during the task");
            }
            break;
          default:
            break;
        }
      } catch (...) {
        fail();
      }
    }
    if (!failure) {
      try {
        on_idle();
      } catch (...) {
        fail();
      }
    }
    // local_error is written before local_done (atomic), so it is read only after it.
    if (!cancel_sent && (failure || (local_done && local_error) || progress.IsCancelled())) {
      cancel_sent = true;
      local_progress.RequestCancel();
      for (int r = 1; r < session.size(); ++r)
        if (busy[r]) session.Send(r, kTagCancel, {});
    }
    if (!m) std::this_thread::sleep_for(kPoll);
  }
  thread.join();
  if (failure) std::rethrow_exception(failure);
  progress.ThrowIfCancelled();
  if (local_error) std::rethrow_exception(local_error);
}

// Every worker must still be in the job (one that left after a signal cannot take a task).
void RequireAllRanks(const Session& session) {
  for (int r = 1; r < session.size(); ++r)
    if (session.IsGone(r))
      throw InputError(session.Describe(r) + " has left the job (signal); restart the job");
}

std::string PerImage(uint64_t bytes, size_t images) {
  char b[160];
  std::snprintf(b, sizeof b, "%.1f MB (%.0f kB per image)", bytes / 1e6,
                images ? bytes / 1e3 / images : 0.0);
  return b;
}

}  // namespace

MpiStageExecutor::MpiStageExecutor(Session& session) : session_(session) {
  if (session_.rank() != 0) throw InternalError("MpiStageExecutor: rank 0 only");
  std::string ranks;
  for (int r = 0; r < session_.size(); ++r)
    ranks += (r ? ", " : "") + std::to_string(r) + " " + session_.ranks()[r].host + " (pid " +
             std::to_string(session_.ranks()[r].pid) + ")";
  LogInfo("distributed: " + std::to_string(session_.size()) + " ranks: " + ranks);
}

void MpiStageExecutor::ExtractSift(
    const std::vector<ImageToExtract>& images, const SiftOptions& options, Progress& progress,
    const std::function<void(size_t index, ExtractedImage&& image)>& sink) {
  const int ranks = session_.size();
  if (ranks == 1 || images.size() <= 1) return ExtractSiftFiles(images, options, progress, sink);
  const auto problems = options.Check();
  if (!problems.empty()) throw InputError("feature settings: " + problems.front());
  // Largest first, each to the rank with the fewest bytes so far.
  std::vector<uint64_t> size(images.size(), 1);
  for (size_t i = 0; i < images.size(); ++i) {
    std::error_code ec;
    const auto s = std::filesystem::file_size(images[i].path, ec);
    if (!ec) size[i] = std::max<uint64_t>(s, 1);
  }
  std::vector<size_t> order(images.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return size[a] > size[b]; });
  std::vector<uint64_t> load(ranks, 0);
  std::vector<std::vector<size_t>> share(ranks);
  for (const size_t i : order) {
    const int r = static_cast<int>(std::min_element(load.begin(), load.end()) - load.begin());
    load[r] += size[i];
    share[r].push_back(i);
  }
  RequireAllRanks(session_);
  const std::string options_json = schema::Write(matching::SiftSchema(), options).dump();
  const uint64_t received0 = session_.bytes_received();
  std::vector<char> busy(ranks, 0);
  for (int r = 1; r < ranks; ++r) {
    if (share[r].empty()) continue;
    ByteWriter w;
    w.Put(TaskKind::kFeatures);
    w.PutString(options_json);
    w.Put<uint64_t>(share[r].size());
    for (const size_t i : share[r]) {
      w.Put<uint64_t>(i);
      w.PutString(images[i].name);
      w.PutString(images[i].path.string());
    }
    session_.Send(r, kTagTask, w.bytes());
    busy[r] = 1;
  }
  // Finished images wait here until every image before them went to the sink.
  std::mutex mutex;
  std::vector<std::optional<ExtractedImage>> ready(images.size());
  std::vector<int> from(images.size(), 0);
  size_t next = 0;
  auto local = [&](Progress& p) {
    std::vector<ImageToExtract> mine;
    for (const size_t i : share[0]) mine.push_back(images[i]);
    ExtractSiftFiles(mine, options, p, [&](size_t k, ExtractedImage&& e) {
      std::lock_guard lock(mutex);
      ready[share[0][k]] = std::move(e);
    });
  };
  auto on_result = [&](const Message& m) {
    ByteReader r(m.bytes);
    const uint64_t i = r.Get<uint64_t>();
    if (i >= images.size()) throw InternalError("distributed: features of an unknown image");
    ExtractedImage e;
    e.width = r.Get<int32_t>();
    e.height = r.Get<int32_t>();
    e.features = GetFeatures(r);
    std::lock_guard lock(mutex);
    ready[i] = std::move(e);
    from[i] = m.source;
  };
  auto flush = [&] {
    for (;;) {
      std::optional<ExtractedImage> e;
      {
        std::lock_guard lock(mutex);
        if (next >= images.size() || !ready[next]) return;
        e = std::move(ready[next]);
        ready[next].reset();
      }
      const size_t count = e->features.size();
      sink(next, std::move(*e));
      ++next;
      progress.Report(static_cast<double>(next) / images.size(),
                      images[next - 1].name + " (" + std::to_string(count) + " keypoints, rank " +
                          std::to_string(from[next - 1]) + ")");
    }
  };
  Gather(session_, busy, local, progress, on_result, flush);
  flush();
  if (next != images.size()) throw InternalError("distributed: an image's features are missing");
  LogInfo("distributed: features of " + std::to_string(images.size()) + " images over " +
          std::to_string(ranks) + " ranks; received " +
          PerImage(session_.bytes_received() - received0, images.size() - share[0].size()));
}

matching::MatchingRun MpiStageExecutor::MatchPairs(const pipeline::MatchingInputs& in,
                                                   const std::vector<std::pair<int, int>>& pairs,
                                                   matching::MatcherKind kind,
                                                   const pipeline::ProjectScene& scene,
                                                   const matching::MatchingOptions& options,
                                                   Progress& progress) {
  const int ranks = std::min<int>(session_.size(), static_cast<int>(pairs.size()));
  if (ranks <= 1 || kind == matching::MatcherKind::kReconstructing) {
    if (kind == matching::MatcherKind::kReconstructing && session_.size() > 1)
      LogInfo("distributed: the reconstructing matcher runs on rank 0 (it is not pairwise)");
    return matching::MatchPairs(in.images, pairs, kind, in.scene.get(), in.plane_height, options,
                                progress);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const int n_images = static_cast<int>(in.images.size());
  for (const auto& [i, j] : pairs)
    if (i < 0 || j < 0 || i >= n_images || j >= n_images || i == j)
      throw InputError("matching: invalid image pair (" + std::to_string(i) + ", " +
                       std::to_string(j) + ")");
  // One contiguous range of the pairs per rank.
  std::vector<size_t> begin(ranks + 1);
  for (int r = 0; r <= ranks; ++r) begin[r] = pairs.size() * r / ranks;
  RequireAllRanks(session_);
  const std::string options_json = schema::Write(matching::MatchingSchema(), options).dump();
  const uint64_t sent0 = session_.bytes_sent(), received0 = session_.bytes_received();
  size_t images_sent = 0;
  std::vector<char> busy(session_.size(), 0);
  for (int r = 1; r < ranks; ++r) {
    std::map<int, uint32_t> on_rank;  // image -> index on rank r, in image order
    for (size_t p = begin[r]; p < begin[r + 1]; ++p) {
      on_rank[pairs[p].first] = 0;
      on_rank[pairs[p].second] = 0;
    }
    ByteWriter w;
    w.Put(TaskKind::kMatching);
    w.PutString(options_json);
    w.Put<int32_t>(static_cast<int32_t>(kind));
    w.Put(in.plane_height);
    w.Put<uint8_t>(scene.kind == selection::SceneKind::kDem && scene.surface);
    w.Put(scene.plane_z);
    w.Put<uint64_t>(on_rank.size());
    uint32_t k = 0;
    for (auto& [image, index] : on_rank) {
      index = k++;
      const matching::MatchImage& m = in.images[image];
      w.PutString(m.name);
      w.Put(m.intrinsics);
      PutPose(w, m.pose);
      w.Put<int32_t>(m.group);
      PutFeatures(w, m.features);
    }
    images_sent += on_rank.size();
    w.Put<uint64_t>(begin[r + 1] - begin[r]);
    for (size_t p = begin[r]; p < begin[r + 1]; ++p) {
      w.Put<uint64_t>(p);
      w.Put<uint32_t>(on_rank[pairs[p].first]);
      w.Put<uint32_t>(on_rank[pairs[p].second]);
    }
    session_.Send(r, kTagTask, w.bytes());
    busy[r] = 1;
  }
  std::vector<matching::PairResult> results(pairs.size());
  double setup_s = 0;
  std::atomic<size_t> done{0};
  std::mutex mutex;
  auto local = [&](Progress& p) {
    const std::vector<std::pair<int, int>> mine(pairs.begin(), pairs.begin() + begin[1]);
    std::vector<size_t> seed(mine.size());
    for (size_t q = 0; q < seed.size(); ++q) seed[q] = q;
    double s = 0;
    auto r = matching::MatchPairList(in.images, mine, kind, in.scene.get(), in.plane_height,
                                     options, p, seed, &s);
    std::lock_guard lock(mutex);
    std::move(r.begin(), r.end(), results.begin());
    setup_s += s;
    done += mine.size();
  };
  auto on_result = [&](const Message& m) {
    ByteReader rd(m.bytes);
    const uint64_t n = rd.Get<uint64_t>();
    for (uint64_t q = 0; q < n; ++q) {
      const uint64_t p = rd.Get<uint64_t>();
      if (p >= pairs.size()) throw InternalError("distributed: the result of an unknown pair");
      matching::PairResult r = GetPairResult(rd);
      std::lock_guard lock(mutex);
      results[p] = std::move(r);
    }
    const double s = rd.Get<double>();
    std::lock_guard lock(mutex);
    setup_s += s;
    done += n;
  };
  size_t reported = SIZE_MAX;
  auto report = [&] {
    if (done.load() == reported) return;
    reported = done.load();
    progress.Report(static_cast<double>(done.load()) / pairs.size(),
                    std::string(matching::MatcherName(kind)) + ": " + std::to_string(done.load()) +
                        " of " + std::to_string(pairs.size()) + " pairs");
  };
  Gather(session_, busy, local, progress, on_result, report);
  if (done != pairs.size()) throw InternalError("distributed: a pair's result is missing");
  matching::MatchingRun run;
  run.pairs = std::move(results);
  run.statistics = matching::SummarizePairs(in.images, pairs, kind, run.pairs, setup_s);
  run.statistics.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  LogInfo("distributed: " + std::to_string(pairs.size()) + " pairs over " + std::to_string(ranks) +
          " ranks; sent " + PerImage(session_.bytes_sent() - sent0, images_sent) + ", received " +
          PerImage(session_.bytes_received() - received0, images_sent));
  return run;
}

// ---- ranks > 0 -------------------------------------------------------------------------------

namespace {

// What a worker keeps between tasks: the DEM matcher's scene, built at its first use.
struct WorkerState {
  const Project& project;
  const pipeline::RunOptions& options;
  std::optional<pipeline::ProjectScene> scene;
};

// A task's results as the compute thread produces them, for the MPI thread to send.
struct Outbox {
  std::mutex mutex;
  std::deque<std::vector<uint8_t>> items;
  void Push(std::vector<uint8_t> b) {
    std::lock_guard lock(mutex);
    items.push_back(std::move(b));
  }
  std::optional<std::vector<uint8_t>> Pop() {
    std::lock_guard lock(mutex);
    if (items.empty()) return std::nullopt;
    auto b = std::move(items.front());
    items.pop_front();
    return b;
  }
};

void FeaturesTask(ByteReader& rd, Outbox& out, Progress& progress) {
  SiftOptions options;
  schema::Read(matching::SiftSchema(), nlohmann::json::parse(rd.GetString()), &options, "",
               "features");
  const uint64_t n = rd.Get<uint64_t>();
  std::vector<uint64_t> index(n);
  std::vector<ImageToExtract> images(n);
  for (uint64_t k = 0; k < n; ++k) {
    index[k] = rd.Get<uint64_t>();
    images[k].name = rd.GetString();
    images[k].path = rd.GetString();
  }
  ExtractSiftFiles(images, options, progress, [&](size_t k, ExtractedImage&& e) {
    ByteWriter w;
    w.Put<uint64_t>(index[k]);
    w.Put<int32_t>(e.width);
    w.Put<int32_t>(e.height);
    PutFeatures(w, e.features);
    out.Push(std::move(w.bytes()));
  });
}

void MatchingTask(ByteReader& rd, Outbox& out, WorkerState& state, Progress& progress) {
  matching::MatchingOptions options;
  schema::Read(matching::MatchingSchema(), nlohmann::json::parse(rd.GetString()), &options, "",
               "matching");
  const auto kind = static_cast<matching::MatcherKind>(rd.Get<int32_t>());
  const double plane_height = rd.Get<double>();
  const bool dem = rd.Get<uint8_t>() != 0;
  const double plane_z = rd.Get<double>();
  std::vector<matching::MatchImage> images(rd.Get<uint64_t>());
  for (auto& m : images) {
    std::string name = rd.GetString();
    const auto intrinsics = rd.Get<Intrinsics>();
    const Pose pose = GetPose(rd);
    const int group = rd.Get<int32_t>();
    m = matching::MatchImage::Make(std::move(name), intrinsics, pose, GetFeatures(rd));
    m.group = group;
  }
  const uint64_t n = rd.Get<uint64_t>();
  std::vector<size_t> seed(n);
  std::vector<std::pair<int, int>> pairs(n);
  for (uint64_t q = 0; q < n; ++q) {
    seed[q] = rd.Get<uint64_t>();
    pairs[q].first = static_cast<int>(rd.Get<uint32_t>());
    pairs[q].second = static_cast<int>(rd.Get<uint32_t>());
  }
  std::unique_ptr<matching::SceneModel> scene;
  if (dem) {
    if (!state.scene)
      state.scene = pipeline::BuildProjectScene(
          state.project, MakeGeoreference(state.project), selection::SceneKind::kDem,
          pipeline::RunSceneOptions(state.project, state.options), progress);
    if (state.scene->plane_z != plane_z || !state.scene->surface)
      throw InputError("the DEM scene built here differs from rank 0's (plane height " +
                       std::to_string(state.scene->plane_z) + " vs " + std::to_string(plane_z) +
                       "): do all ranks read the same project folder?");
    scene = state.scene->ForMatching();
  } else {
    scene = std::make_unique<matching::PlaneScene>(plane_z);
  }
  double setup_s = 0;
  std::vector<matching::PairResult> results;
  try {
    results = matching::MatchPairList(images, pairs, kind, scene.get(), plane_height, options,
                                      progress, seed, &setup_s);
  } catch (const InputError& e) {
    throw InputError("matching " + std::to_string(n) + " pairs (pair " +
                     std::to_string(seed.front()) + ": " + images[pairs.front().first].name +
                     " - " + images[pairs.front().second].name + " first): " + e.what());
  }
  ByteWriter w;
  w.Put<uint64_t>(n);
  for (uint64_t q = 0; q < n; ++q) {
    w.Put<uint64_t>(seed[q]);
    PutPairResult(w, results[q]);
  }
  w.Put(setup_s);
  out.Push(std::move(w.bytes()));
}

}  // namespace

int RunWorker(Session& session, const Project& project, const pipeline::RunOptions& options,
              Progress& cancel) {
  WorkerState state{project, options, std::nullopt};
  for (;;) {
    const auto task = session.Receive(0, kAnyTag, [&] { return cancel.IsCancelled(); });
    if (!task) break;                     // signal: leave the job
    if (task->tag == kTagQuit) break;     // rank 0 is done
    if (task->tag != kTagTask) continue;  // a cancel that crossed our kTagDone
    Outbox out;
    Progress progress;  // silent; cancelled by rank 0 or a signal
    std::atomic<bool> finished{false};
    std::exception_ptr error;
    std::thread compute([&] {
      try {
        ByteReader rd(task->bytes);
        const auto kind = rd.Get<TaskKind>();
        if (kind == TaskKind::kFeatures)
          FeaturesTask(rd, out, progress);
        else if (kind == TaskKind::kMatching)
          MatchingTask(rd, out, state, progress);
        else
          throw InternalError("distributed: unknown task");
      } catch (...) {
        error = std::current_exception();
      }
      finished = true;
    });
    bool quit = false;
    for (;;) {
      const bool end = finished.load();  // read before the last Pop: no result is left behind
      while (auto b = out.Pop()) session.Send(0, kTagResult, *b);
      if (end) break;
      if (auto m = session.TryReceive(0, kAnyTag)) {
        if (m->tag == kTagCancel || m->tag == kTagQuit) progress.RequestCancel();
        quit |= m->tag == kTagQuit;
      }
      if (cancel.IsCancelled()) progress.RequestCancel();
      std::this_thread::sleep_for(kPoll);
    }
    compute.join();
    // Stopped by rank 0: done (rank 0 knows why); by a signal here, or failed: an error.
    std::string text;
    if (error) {
      try {
        std::rethrow_exception(error);
      } catch (const Cancelled&) {
        if (cancel.IsCancelled()) text = "stopped by a signal";
      } catch (const std::exception& e) {
        text = e.what();
      }
    }
    if (text.empty())
      session.Send(0, kTagDone, {});
    else
      session.Send(0, kTagError, TextBytes(session.Describe(session.rank()) + ": " + text));
    if (quit || cancel.IsCancelled()) break;
  }
  session.Send(0, kTagBye, {});
  return cancel.IsCancelled() ? 1 : 0;
}

}  // namespace aerotri::distributed
