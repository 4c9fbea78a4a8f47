#include "core/util/progress.h"

#include <algorithm>
#include <cstdio>

#include "core/util/error.h"

namespace aerotri {
namespace {
// "stage" + "msg" -> "stage: msg"; a prefix that already ends in ':' or ": " is used as is.
std::string JoinPrefix(const std::string& prefix, const std::string& msg) {
  if (msg.empty()) return prefix;
  std::string p = prefix;
  while (!p.empty() && p.back() == ' ') p.pop_back();
  if (p.empty()) return msg;
  return p.back() == ':' ? p + " " + msg : p + ": " + msg;
}
}  // namespace

void Progress::Report(double fraction, const std::string& message) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  fraction_.store(fraction);
  // Walk up the chain, mapping the fraction into each parent's range.
  Progress* node = this;
  ProgressUpdate u;
  double f = fraction;
  u.message = message;
  while (node->parent_) {
    if (u.stage < 0 && node->stage_ >= 0) {
      u.stage = node->stage_;
      u.stage_fraction = f;
    }
    f = node->begin_ + f * (node->end_ - node->begin_);
    if (!node->prefix_.empty()) u.message = JoinPrefix(node->prefix_, u.message);
    node = node->parent_;
    node->fraction_.store(f);
  }
  u.fraction = f;
  node->OnReport(u);
}

void Progress::ThrowIfCancelled() const {
  if (IsCancelled()) throw Cancelled();
}

std::unique_ptr<Progress> Progress::Sub(double begin, double end, std::string prefix, int stage) {
  auto child = std::make_unique<Progress>();
  child->parent_ = this;
  child->begin_ = std::clamp(begin, 0.0, 1.0);
  child->end_ = std::clamp(end, child->begin_, 1.0);
  child->prefix_ = std::move(prefix);
  child->stage_ = stage;
  return child;
}

void Progress::OnReport(const ProgressUpdate&) {}

Progress& Progress::Null() {
  // Each caller gets a fresh object so that a cancel on one never leaks into another.
  thread_local Progress null;
  null.cancelled_.store(false);
  return null;
}

CallbackProgress::CallbackProgress(Callback cb) {
  if (cb) cb_ = [cb = std::move(cb)](const ProgressUpdate& u) { cb(u.fraction, u.message); };
}

void CallbackProgress::OnReport(const ProgressUpdate& update) {
  std::lock_guard lock(mutex_);
  if (cb_) cb_(update);
}

ConsoleProgress::ConsoleProgress(bool enabled)
    : enabled_(enabled), start_(std::chrono::steady_clock::now()) {}

void ConsoleProgress::OnReport(const ProgressUpdate& update) {
  if (!enabled_) return;
  const double root_fraction = update.fraction;
  const std::string& message = update.message;
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const bool message_changed = message != last_message_;
  if (!message_changed && root_fraction < 1.0 && now - last_print_ < std::chrono::milliseconds(250))
    return;
  last_print_ = now;
  last_message_ = message;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::string tail;
  char b[64];
  if (update.stage >= 0 && root_fraction < 1.0) {
    std::snprintf(b, sizeof b, "stage %.0f%%", update.stage_fraction * 100.0);
    tail = b;
  }
  if (root_fraction > 0.02 && root_fraction < 1.0) {
    std::snprintf(b, sizeof b, "ETA %.0f s", elapsed / root_fraction * (1 - root_fraction));
    tail += (tail.empty() ? "" : ", ") + std::string(b);
  }
  if (!tail.empty()) tail = " (" + tail + ")";
  std::fprintf(stderr, "[%3.0f%%] %s%s\n", root_fraction * 100.0, message.c_str(), tail.c_str());
}

bool ProgressCounter::Tick() {
  const size_t done = ++done_;
  progress_.Report(static_cast<double>(done) / static_cast<double>(total_), message_);
  return !progress_.IsCancelled();
}

}  // namespace aerotri
