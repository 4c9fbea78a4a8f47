#pragma once
// Progress reporting and cancellation for long-running core work (DESIGN.md §2).
//
// Every stage takes a Progress&. It reports a fraction in [0, 1] plus a short message, and
// polls IsCancelled() often (at least every ~100 ms of work). A stage that sees the cancel flag
// throws Cancelled via ThrowIfCancelled() and must leave the workspace as it was before it began.
//
// Thread safety: Report() and IsCancelled() may be called from any thread, concurrently.
// Sinks (OnReport) are invoked on the reporting thread; GUI sinks must marshal to the GUI
// thread themselves (queued signal).

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace aerotri {

// One report as the root progress sees it.
struct ProgressUpdate {
  double fraction = 0;  // of the root, in [0, 1]
  std::string message;  // with the prefixes of every Sub on the way up
  // The stage the report comes from: the tag of the nearest Sub(..., stage) on the way up (a
  // pipeline::Stage for runs, core/pipeline/stage_table.h), -1 when none is tagged; and the
  // fraction of that stage done.
  int stage = -1;
  double stage_fraction = 0;
};

class Progress {
 public:
  virtual ~Progress() = default;

  // fraction in [0, 1] of this Progress' range; values outside are clamped.
  void Report(double fraction, const std::string& message);
  // Cancel flag: set from any thread (GUI Cancel button, SIGINT handler).
  void RequestCancel() { cancel_root()->cancelled_.store(true); }
  bool IsCancelled() const { return cancel_root()->cancelled_.load(); }
  void ThrowIfCancelled() const;

  double fraction() const { return fraction_.load(); }

  // A child that maps its [0, 1] onto [begin, end] of this one, sharing the cancel flag.
  // The child must not outlive its parent. A stage >= 0 tags the reports from the child and its
  // descendants (ProgressUpdate::stage).
  std::unique_ptr<Progress> Sub(double begin, double end, std::string prefix = {}, int stage = -1);

  // A progress that reports nowhere and is never cancelled unless asked to be.
  static Progress& Null();

 protected:
  // Called on the ROOT progress with the report mapped into its range.
  virtual void OnReport(const ProgressUpdate& update);

 private:
  const Progress* cancel_root() const { return parent_ ? parent_->cancel_root() : this; }
  Progress* cancel_root() { return parent_ ? parent_->cancel_root() : this; }

  Progress* parent_ = nullptr;
  double begin_ = 0.0, end_ = 1.0;
  std::string prefix_;
  int stage_ = -1;
  std::atomic<double> fraction_{0.0};
  std::atomic<bool> cancelled_{false};
};

// Calls a function on every report (thread-safe through a mutex).
class CallbackProgress : public Progress {
 public:
  using Callback = std::function<void(double fraction, const std::string& message)>;
  using UpdateCallback = std::function<void(const ProgressUpdate&)>;
  explicit CallbackProgress(Callback cb);
  explicit CallbackProgress(UpdateCallback cb) : cb_(std::move(cb)) {}

 protected:
  void OnReport(const ProgressUpdate& update) override;

 private:
  std::mutex mutex_;
  UpdateCallback cb_;
};

// Prints "[ 42%] message" lines to stderr, rate-limited to a few per second, with an ETA; a
// report from a tagged stage adds how much of the stage is done: "[ 42%] matching: pair 3/40
// (stage 35%, ETA 20 s)". Used by aerotri-cli.
class ConsoleProgress : public Progress {
 public:
  explicit ConsoleProgress(bool enabled = true);

 protected:
  void OnReport(const ProgressUpdate& update) override;

 private:
  bool enabled_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_print_;
  std::string last_message_;
};

// Counts finished work items from several threads and reports them as a fraction.
class ProgressCounter {
 public:
  ProgressCounter(Progress& progress, size_t total, std::string message)
      : progress_(progress), total_(total == 0 ? 1 : total), message_(std::move(message)) {}
  // Marks one item as done; reports the new fraction. Returns false when cancelled.
  bool Tick();

 private:
  Progress& progress_;
  size_t total_;
  std::string message_;
  std::atomic<size_t> done_{0};
};

}  // namespace aerotri
