#include "app/gui/job_runner.h"

#include <QRunnable>
#include <QThreadPool>
#include <exception>

#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::gui {

ProgressUpdate JobProgress::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

void JobProgress::OnReport(const ProgressUpdate& update) {
  std::lock_guard lock(mutex_);
  latest_ = update;
}

JobRunner::JobRunner(QObject* parent) : QObject(parent), mailbox_(std::make_shared<Mailbox>()) {
  mailbox_->runner = this;
}

JobRunner::~JobRunner() {
  {
    // From here on no worker posts to this runner; what it posted before is removed from the
    // event queue by ~QObject, unprocessed.
    std::lock_guard lock(mailbox_->mutex);
    mailbox_->runner = nullptr;
  }
  CancelAll();
}

void JobRunner::StartErased(const std::string& kind, ErasedWork work,
                            std::function<void(std::shared_ptr<void>)> deliver,
                            std::function<void(const std::string&)> failed) {
  Cancel(kind);
  Job job;
  job.id = next_id_++;
  job.progress = std::make_shared<JobProgress>();
  job.deliver = std::move(deliver);
  job.failed = std::move(failed);
  const uint64_t id = job.id;
  std::shared_ptr<JobProgress> progress = job.progress;
  jobs_[kind] = std::move(job);
  std::shared_ptr<Mailbox> mailbox = mailbox_;
  QThreadPool::globalInstance()->start(
      [mailbox, kind, id, progress, work = std::move(work)]() mutable {
        Outcome out;
        if (progress->dropped()) {
          out.cancelled = true;  // superseded or cancelled while queued: do not start it at all
        } else {
          try {
            out.result = work(*progress);
          } catch (const Cancelled&) {
            out.cancelled = true;
          } catch (const std::exception& e) {
            out.failed = true;
            out.error = e.what();
          } catch (...) {
            out.failed = true;
            out.error = "unknown internal error";
          }
        }
        work = nullptr;  // what the work holds is released here, on the worker
        std::lock_guard lock(mailbox->mutex);
        if (!mailbox->runner) return;
        JobRunner* runner = mailbox->runner;
        QMetaObject::invokeMethod(
            runner,
            [runner, kind, id, out = std::move(out)]() mutable {
              runner->Finish(kind, id, std::move(out));
            },
            Qt::QueuedConnection);
      });
}

void JobRunner::Finish(const std::string& kind, uint64_t id, Outcome outcome) {
  auto it = jobs_.find(kind);
  // Cancelled or superseded after the work ended: the result is dropped.
  if (it == jobs_.end() || it->second.id != id) return;
  Job job = std::move(it->second);
  jobs_.erase(it);                // before the callback: it may start the next job of this kind
  if (outcome.cancelled) return;  // interrupted (Interrupt) and its work threw Cancelled
  if (outcome.failed) {
    if (job.failed)
      job.failed(outcome.error);
    else
      LogError(kind + ": " + outcome.error);
  } else {
    job.deliver(std::move(outcome.result));
  }
  emit jobFinished(QString::fromStdString(kind));
}

void JobRunner::Cancel(const std::string& kind) {
  auto it = jobs_.find(kind);
  if (it == jobs_.end()) return;
  it->second.progress->Drop();
  jobs_.erase(it);
}

void JobRunner::Interrupt(const std::string& kind) {
  if (auto it = jobs_.find(kind); it != jobs_.end()) it->second.progress->RequestCancel();
}

void JobRunner::CancelAll() {
  for (auto& [kind, job] : jobs_) job.progress->Drop();
  jobs_.clear();
}

std::optional<JobStatus> JobRunner::Status(const std::string& kind) const {
  const auto it = jobs_.find(kind);
  if (it == jobs_.end()) return std::nullopt;
  const ProgressUpdate u = it->second.progress->latest();
  return JobStatus{u.fraction, u.message, u.stage, u.stage_fraction};
}

}  // namespace aerotri::gui
