#include "core/distributed/session.h"

#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <thread>

#include "core/distributed/wire.h"
#include "core/util/error.h"

namespace aerotri::distributed {
namespace {

constexpr uint64_t kChunk = uint64_t{1} << 30;  // bytes per MPI message, far below INT_MAX
constexpr auto kPoll = std::chrono::milliseconds(1);

void Check(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw InternalError(std::string("MPI: ") + call + " failed: " + std::string(text, length));
}

}  // namespace

Session::Session() {
  int provided = 0;
  Check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw InternalError("MPI: the library gives no MPI_THREAD_FUNNELED support");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  char name[MPI_MAX_PROCESSOR_NAME];
  int length = 0;
  MPI_Get_processor_name(name, &length);
  host_.assign(name, length);
  gone_.assign(size_, 0);
  // Every rank's host and PID on rank 0 (fixed-size records), for messages and the log.
  struct Record {
    char host[MPI_MAX_PROCESSOR_NAME];
    int64_t pid;
  };
  Record mine{};
  std::copy(host_.begin(), host_.end(), mine.host);
  mine.pid = static_cast<int64_t>(getpid());
  std::vector<Record> all(rank_ == 0 ? size_ : 1);
  Check(MPI_Gather(&mine, sizeof(Record), MPI_BYTE, all.data(), sizeof(Record), MPI_BYTE, 0,
                   MPI_COMM_WORLD),
        "MPI_Gather");
  if (rank_ == 0)
    for (const Record& r : all)
      ranks_.push_back({std::string(r.host, strnlen(r.host, sizeof r.host)), r.pid});
  else
    ranks_.push_back({host_, mine.pid});
}

Session::~Session() {
  try {
    Shutdown();
  } catch (...) {  // a destructor does not throw; MPI_Finalize still runs
  }
  MPI_Finalize();
}

std::string Session::Describe(int rank) const {
  std::string host = rank == rank_ ? host_ : "?";
  if (rank_ == 0 && rank >= 0 && rank < static_cast<int>(ranks_.size())) host = ranks_[rank].host;
  return "rank " + std::to_string(rank) + " on host " + host;
}

void Session::Send(int dest, int tag, const std::vector<uint8_t>& bytes) {
  const uint64_t size = bytes.size();
  Check(MPI_Send(&size, 1, MPI_UINT64_T, dest, tag, MPI_COMM_WORLD), "MPI_Send");
  for (uint64_t at = 0; at < size; at += kChunk) {
    const int n = static_cast<int>(std::min(kChunk, size - at));
    Check(MPI_Send(bytes.data() + at, n, MPI_BYTE, dest, tag, MPI_COMM_WORLD), "MPI_Send");
  }
  bytes_sent_ += size + sizeof size;
}

std::optional<Message> Session::TryReceive(int source, int tag) {
  int flag = 0;
  MPI_Status status;
  Check(MPI_Iprobe(source == kAnySource ? MPI_ANY_SOURCE : source,
                   tag == kAnyTag ? MPI_ANY_TAG : tag, MPI_COMM_WORLD, &flag, &status),
        "MPI_Iprobe");
  if (!flag) return std::nullopt;
  Message m;
  m.source = status.MPI_SOURCE;
  m.tag = status.MPI_TAG;
  uint64_t size = 0;
  Check(MPI_Recv(&size, 1, MPI_UINT64_T, m.source, m.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  m.bytes.resize(size);
  for (uint64_t at = 0; at < size; at += kChunk) {
    const int n = static_cast<int>(std::min(kChunk, size - at));
    Check(MPI_Recv(m.bytes.data() + at, n, MPI_BYTE, m.source, m.tag, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE),
          "MPI_Recv");
  }
  bytes_received_ += size + sizeof size;
  return m;
}

std::optional<Message> Session::Receive(int source, int tag, const std::function<bool()>& stop) {
  for (;;) {
    if (auto m = TryReceive(source, tag)) return m;
    if (stop && stop()) return std::nullopt;
    std::this_thread::sleep_for(kPoll);
  }
}

void Session::MarkGone(int rank) {
  if (rank >= 0 && rank < size_) gone_[rank] = 1;
}

bool Session::IsGone(int rank) const {
  return rank >= 0 && rank < size_ && gone_[rank];
}

void Session::Shutdown() {
  if (rank_ != 0 || shut_down_) return;
  shut_down_ = true;
  int waiting = 0;
  for (int r = 1; r < size_; ++r)
    if (!gone_[r]) {
      Send(r, kTagQuit, {});
      ++waiting;
    }
  while (waiting > 0) {
    const auto m = Receive(kAnySource, kAnyTag);
    if (m->tag == kTagBye && !gone_[m->source]) {
      gone_[m->source] = 1;
      --waiting;
    }
  }
}

}  // namespace aerotri::distributed
