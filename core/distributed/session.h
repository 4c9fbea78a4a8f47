#pragma once
// A thin RAII wrapper over the MPI C API for `aerotri-cli run --distributed` (issue 19): one
// Session per process initialises MPI (MPI_THREAD_FUNNELED: only the thread that made the
// Session calls MPI; the stages' worker threads never do) and finalises it. Nothing else in
// Aerotri touches MPI, so a run without --distributed never initialises it.
//
// Messages are byte buffers with a tag (Tag below: the protocol of executor.h). A buffer of any
// size goes as a header (its size) and chunks of at most 1 GiB, so the int counts of MPI never
// overflow; messages from one rank arrive in the order it sent them. Waiting polls with a short
// sleep instead of a blocking MPI_Recv, which in Open MPI spins a core: an idle rank (the
// workers during the adjustment, rank 0 while the workers extract) leaves its core to the
// ranks that compute.
//
// Shutdown: rank 0 ends the job's worker loops (kQuit; each worker answers kBye). The
// destructor of rank 0's Session does it when it was not done, so an error on rank 0 (a
// refused gate, a failing stage) still ends every rank cleanly and rank 0's message and exit
// code are the job's.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace aerotri::distributed {

enum Tag : int {
  kTagTask = 1,  // rank 0 -> worker: a task (features or matching)
  kTagResult,    // worker -> rank 0: one part of a task's result
  kTagDone,      // worker -> rank 0: the task is finished (after its results)
  kTagError,     // worker -> rank 0: the task failed (text naming rank, host and item)
  kTagCancel,    // rank 0 -> worker: stop the current task
  kTagQuit,      // rank 0 -> worker: leave the worker loop
  kTagBye,       // worker -> rank 0: leaving (answer to kTagQuit, or after a signal)
};

inline constexpr int kAnySource = -1;
inline constexpr int kAnyTag = -1;

struct Message {
  int source = 0;
  int tag = 0;
  std::vector<uint8_t> bytes;
};

// One rank's view of the job: who it is, who the others are.
struct RankInfo {
  std::string host;
  int64_t pid = 0;
};

class Session {
 public:
  // MPI_Init_thread; InternalError when MPI cannot give MPI_THREAD_FUNNELED. Gathers every
  // rank's host and PID on rank 0 (ranks()).
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  const std::string& host() const { return host_; }
  // Rank 0: host and PID of every rank (index = rank); other ranks: only their own entry.
  const std::vector<RankInfo>& ranks() const { return ranks_; }
  // "rank 2 on host node07"
  std::string Describe(int rank) const;

  // Blocking send (buffered by MPI or matched by the receiver's next Receive).
  void Send(int dest, int tag, const std::vector<uint8_t>& bytes);
  // A waiting message from source with tag (kAnySource / kAnyTag: any), or nullopt at once.
  std::optional<Message> TryReceive(int source = kAnySource, int tag = kAnyTag);
  // Waits for a message, polling every millisecond; returns nullopt when stop() turns true.
  std::optional<Message> Receive(int source, int tag, const std::function<bool()>& stop = {});

  uint64_t bytes_sent() const { return bytes_sent_; }
  uint64_t bytes_received() const { return bytes_received_; }

  // Rank 0: tells every worker that has not left yet to leave its loop and waits for the
  // goodbyes, dropping whatever else arrives. Once; a no-op on the other ranks.
  void Shutdown();
  // Marks a worker as gone (it said kTagBye on its own).
  void MarkGone(int rank);
  bool IsGone(int rank) const;

 private:
  int rank_ = 0, size_ = 1;
  std::string host_;
  std::vector<RankInfo> ranks_;
  std::vector<char> gone_;
  bool shut_down_ = false;
  uint64_t bytes_sent_ = 0, bytes_received_ = 0;
};

}  // namespace aerotri::distributed
