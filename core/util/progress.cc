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
  double f = fraction;
  std::string msg = message;
  while (node->parent_) {
    f = node->begin_ + f * (node->end_ - node->begin_);
    if (!node->prefix_.empty()) msg = JoinPrefix(node->prefix_, msg);
    node = node->parent_;
    node->fraction_.store(f);
  }
  node->OnReport(f, msg);
}

void Progress::ThrowIfCancelled() const {
  if (IsCancelled()) throw Cancelled();
}

std::unique_ptr<Progress> Progress::Sub(double begin, double end, std::string prefix) {
  auto child = std::make_unique<Progress>();
  child->parent_ = this;
  child->begin_ = std::clamp(begin, 0.0, 1.0);
  child->end_ = std::clamp(end, child->begin_, 1.0);
  child->prefix_ = std::move(prefix);
  return child;
}

void Progress::OnReport(double, const std::string&) {}

Progress& Progress::Null() {
  // Each caller gets a fresh object so that a cancel on one never leaks into another.
  thread_local Progress null;
  null.cancelled_.store(false);
  return null;
}

void CallbackProgress::OnReport(double root_fraction, const std::string& message) {
  std::lock_guard lock(mutex_);
  if (cb_) cb_(root_fraction, message);
}

ConsoleProgress::ConsoleProgress(bool enabled)
    : enabled_(enabled), start_(std::chrono::steady_clock::now()) {}

void ConsoleProgress::OnReport(double root_fraction, const std::string& message) {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const bool message_changed = message != last_message_;
  if (!message_changed && root_fraction < 1.0 && now - last_print_ < std::chrono::milliseconds(250))
    return;
  last_print_ = now;
  last_message_ = message;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  char eta[32] = "";
  if (root_fraction > 0.02 && root_fraction < 1.0)
    std::snprintf(eta, sizeof eta, " (ETA %.0f s)", elapsed / root_fraction * (1 - root_fraction));
  std::fprintf(stderr, "[%3.0f%%] %s%s\n", root_fraction * 100.0, message.c_str(), eta);
}

bool ProgressCounter::Tick() {
  const size_t done = ++done_;
  progress_.Report(static_cast<double>(done) / static_cast<double>(total_), message_);
  return !progress_.IsCancelled();
}

}  // namespace aerotri
