#pragma once
// JobRunner: the GUI's one way to run a synchronous core call off the GUI thread (issue 16 §4).
//
// The shape is COLMAP's controller thread (controllers/base_controller.h, util/threading.h):
// the algorithm is a plain synchronous function that polls an injected stop flag, and the
// runner adds the thread. Here the function is `T work(Progress&)`: it runs on a worker of
// Qt's global thread pool, observes cancellation through the core's Progress
// (core/util/progress.h: IsCancelled() / ThrowIfCancelled(), Cancelled thrown), and the runner
// delivers its result, or the message of the exception it threw, on the GUI thread.
//
// Jobs have a kind (a string chosen by the owner, e.g. "pair data" or "pyramid:IMG_0001"). A
// kind has at most one live job: Start() of a kind cancels the job already running under it,
// and the stale job's result is dropped even if its work completes. A cancelled job never
// delivers anything: neither its result nor its error.
//
// Ownership and threads. A job's work must own everything it touches (copies, shared_ptrs;
// never the owner's `this`): it may outlive the runner. The callbacks (done, failed) stay on the
// GUI thread with the runner and are called only from its event loop, so they may use `this`
// of the runner's owner. The runner is GUI-thread only; the work's Progress is thread-safe.
//
// Destruction policy (~JobRunner, CancelAll): every job is cancelled, and nothing waits for
// one. Work that observes cancellation (pipeline stages, pyramid builds, view selection) ends
// within its polling interval (~100 ms, progress.h); work that cannot (LoadRun's decoding, a
// SQLite read) runs to its end on its worker thread and its result is destroyed there (or with
// the runner's unprocessed events, if it was already on its way). Waiting on the GUI thread for
// the second kind would block the window for as long as that call takes, without a bound the
// GUI controls, so it is never done; the destructor only takes the mutex a worker holds while
// it posts a result (microseconds). The one wait left is at process exit: app/gui/main.cc
// waits for the global thread pool after the window is gone and before the QApplication is
// destroyed, bounded by the longest uncancellable call still running.

#include <QObject>
#include <QString>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "core/util/progress.h"

namespace aerotri::gui {

// The Progress a job's work reports to: keeps the latest root fraction and message for the GUI
// to poll (no signal per report: a stage reports thousands of times).
class JobProgress : public Progress {
 public:
  ProgressUpdate latest() const;
  // Cancelled and its result unwanted (JobRunner::Cancel): a job not started yet never starts.
  void Drop() {
    dropped_.store(true);
    RequestCancel();
  }
  bool dropped() const { return dropped_.load(); }

 protected:
  void OnReport(const ProgressUpdate& update) override;

 private:
  mutable std::mutex mutex_;
  ProgressUpdate latest_;
  std::atomic<bool> dropped_{false};
};

// What a job's owner can poll about its running job.
struct JobStatus {
  double fraction = 0;  // root fraction in [0, 1]
  std::string message;  // latest progress message
  int stage = -1;       // the reporting stage's tag (ProgressUpdate::stage), -1: none
  double stage_fraction = 0;
};

class JobRunner : public QObject {
  Q_OBJECT
 public:
  explicit JobRunner(QObject* parent = nullptr);
  // Cancels every job; waits for none (see the policy above).
  ~JobRunner() override;

  // Runs `work` on a worker thread as the live job of `kind`, cancelling the job of that kind
  // that is still running. Later, on the GUI thread: `done(result)` when the work returned,
  // `failed(message)` when it threw anything but Cancelled (without `failed` the message is
  // logged as an error). Neither is called when the job is cancelled first.
  // `work`: callable as T(Progress&) with a movable T, copyable; `done`: callable with a T&&.
  template <typename Work, typename Done>
  void Start(const std::string& kind, Work work, Done done,
             std::function<void(const std::string&)> failed = {});

  // Cancels the live job of `kind` (no-op if there is none); its result is dropped.
  void Cancel(const std::string& kind);
  // Sets the cancel flag of the live job of `kind` but keeps the job live: its work runs (also
  // when it had not started yet) and what it then returns (an outcome that says it stopped,
  // say) is still delivered; when it throws Cancelled the job ends without a callback. For jobs
  // whose owner must learn how they ended (a run).
  void Interrupt(const std::string& kind);
  void CancelAll();
  // A job of `kind` has been started and has not delivered (or been cancelled) yet.
  bool IsRunning(const std::string& kind) const { return jobs_.count(kind) != 0; }
  bool IsIdle() const { return jobs_.empty(); }
  size_t RunningCount() const { return jobs_.size(); }
  // Progress of the live job of `kind`.
  std::optional<JobStatus> Status(const std::string& kind) const;

 signals:
  // A job delivered (after its callback returned) or failed; not emitted for cancelled jobs.
  void jobFinished(const QString& kind);

 private:
  // A finished work's outcome as the worker hands it to the GUI thread.
  struct Outcome {
    std::shared_ptr<void> result;  // holds the T (null for void work)
    std::string error;             // what() of the exception, when failed
    bool failed = false, cancelled = false;
  };
  // Shared between the runner and its workers; `runner` is cleared by ~JobRunner, under the
  // mutex, so a worker never posts to a destroyed runner.
  struct Mailbox {
    std::mutex mutex;
    JobRunner* runner = nullptr;
  };
  struct Job {
    uint64_t id = 0;
    std::shared_ptr<JobProgress> progress;
    std::function<void(std::shared_ptr<void>)> deliver;
    std::function<void(const std::string&)> failed;
  };
  using ErasedWork = std::function<std::shared_ptr<void>(Progress&)>;

  void StartErased(const std::string& kind, ErasedWork work,
                   std::function<void(std::shared_ptr<void>)> deliver,
                   std::function<void(const std::string&)> failed);
  void Finish(const std::string& kind, uint64_t id, Outcome outcome);

  std::shared_ptr<Mailbox> mailbox_;
  std::map<std::string, Job> jobs_;  // the live job of each kind
  uint64_t next_id_ = 1;
};

template <typename Work, typename Done>
void JobRunner::Start(const std::string& kind, Work work, Done done,
                      std::function<void(const std::string&)> failed) {
  using T = std::decay_t<std::invoke_result_t<Work&, Progress&>>;
  static_assert(!std::is_void_v<T>, "a job's work returns its result");
  ErasedWork erased = [work = std::move(work)](Progress& progress) mutable {
    return std::static_pointer_cast<void>(std::make_shared<T>(work(progress)));
  };
  auto deliver = [done = std::move(done)](std::shared_ptr<void> result) mutable {
    done(std::move(*static_cast<T*>(result.get())));
  };
  StartErased(kind, std::move(erased), std::move(deliver), std::move(failed));
}

}  // namespace aerotri::gui
