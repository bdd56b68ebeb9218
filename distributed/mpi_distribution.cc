// The MPI distribution (distributed/distribution.h): rank 0 schedules and
// emits, every rank computes. Rank 0's main thread alone calls MPI
// (MPI_THREAD_FUNNELED); its own share runs on a thread of its own. Every
// wait polls (MPI_Iprobe, then a short sleep) rather than blocking in MPI,
// whose blocking calls spin on a core that the computing threads need.
#include <fcntl.h>
#include <mpi.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "distributed/distribution.h"
#include "model/input_error.h"
#include "model/interrupt.h"
#include "model/out_of_memory.h"

namespace dpmsr {
namespace {

// What a rank has computed so far: items, and the wall and CPU seconds of
// their work.
struct Share {
  int64_t items = 0;
  double busy = 0, cpu = 0;
};

// The CPU seconds of the calling thread.
double ThreadCpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Runs `work` on `payload`, adding its time to `share`.
std::string TimedWork(const std::function<std::string(const std::string&)>& work,
                      const std::string& payload, Share& share) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu = ThreadCpuSeconds();
  std::string result = work(payload);
  share.busy += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  share.cpu += ThreadCpuSeconds() - cpu;
  ++share.items;
  return result;
}

// "note: ranks: 0: 40 items, 12.1 s busy (11.9 s CPU); 1: ...; slowest
// busy / mean 1.02" on standard error.
void PrintShares(const std::vector<Share>& shares) {
  std::string text = "note: ranks:";
  double slowest = 0, total = 0;
  for (size_t rank = 0; rank < shares.size(); ++rank) {
    const Share& s = shares[rank];
    text += fmt::format("{} {}: {} items, {:.1f} s busy ({:.1f} s CPU)", rank == 0 ? "" : ";", rank,
                        s.items, s.busy, s.cpu);
    slowest = std::max(slowest, s.busy);
    total += s.busy;
  }
  if (total > 0) {
    text += fmt::format("; slowest busy / mean {:.2f}",
                        slowest / (total / static_cast<double>(shares.size())));
  }
  std::fprintf(stderr, "%s\n", text.c_str());
}

// The messages between rank 0 and the others.
enum Tag : int {
  kReady = 1,        // rank -> 0: its Share, then its last batch's results (none at first)
  kBatch = 2,        // 0 -> rank: items to run
  kFinish = 3,       // 0 -> rank: the run is over; int32 exit status
  kFailed = 4,       // rank -> 0: int32 exit status, then the error's text
  kInterrupted = 5,  // rank -> 0: int32 signal
};

constexpr auto kPollPause = std::chrono::microseconds(200);

bool mpi_started = false;
bool run_in_progress = false;  // rank 0: Run began and has not completed
bool run_completed = false;    // rank 0: Run completed
int world_rank = 0, world_size = 1;

// (index, bytes) pairs, as one message's bytes: per pair an int64 index,
// a uint64 length and the bytes.
using Items = std::vector<std::pair<int64_t, std::string>>;

std::string Pack(const Items& items) {
  std::string out;
  for (const auto& item : items) {
    const int64_t index = item.first;
    const uint64_t length = item.second.size();
    out.append(reinterpret_cast<const char*>(&index), sizeof index);
    out.append(reinterpret_cast<const char*>(&length), sizeof length);
    out += item.second;
  }
  return out;
}

Items Unpack(const std::string& bytes) {
  Items items;
  for (size_t at = 0; at + 16 <= bytes.size();) {
    int64_t index;
    uint64_t length;
    std::memcpy(&index, bytes.data() + at, 8);
    std::memcpy(&length, bytes.data() + at + 8, 8);
    at += 16;
    items.emplace_back(index, bytes.substr(at, length));
    at += length;
  }
  return items;
}

std::string Int32Bytes(int32_t value) {
  return std::string(reinterpret_cast<const char*>(&value), sizeof value);
}

int32_t BytesInt32(const std::string& bytes) {
  int32_t value = 0;
  std::memcpy(&value, bytes.data(), std::min(bytes.size(), sizeof value));
  return value;
}

void Send(int rank, Tag tag, const std::string& bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, rank, tag, MPI_COMM_WORLD);
}

// A message received.
struct Message {
  int source = 0;
  int tag = 0;
  std::string bytes;
};

// The next message from `source` (MPI_ANY_SOURCE: anyone) if one has
// arrived, else false.
bool Poll(int source, Message* m) {
  int arrived = 0;
  MPI_Status status;
  MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
  if (!arrived) return false;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  m->source = status.MPI_SOURCE;
  m->tag = status.MPI_TAG;
  m->bytes.assign(static_cast<size_t>(count), '\0');
  MPI_Recv(m->bytes.data(), count, MPI_BYTE, m->source, m->tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return true;
}

// The exit status and text of the error `e`, as the CLI would print it
// (without "error: ").
std::pair<int, std::string> Describe(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& x) {
    return {2, x.what()};
  } catch (const Interrupted& x) {
    return {128 + x.signal(), x.what()};
  } catch (const std::bad_alloc&) {
    std::string text = OutOfMemoryMessage(ActivityAtFailure());
    if (text.rfind("error: ", 0) == 0) text.erase(0, 7);
    return {2, text};
  } catch (const std::exception& x) {
    return {1, x.what()};
  } catch (...) {
    return {1, "unknown exception"};
  }
}

// Rank 0's state shared with the thread that computes its own share.
struct Shared {
  std::mutex mutex;
  std::vector<std::string> payloads;
  std::function<std::string(const std::string&)> work;
  int64_t next = 0;  // the first item not handed out
  std::map<int64_t, std::string> results;
  std::exception_ptr error;
  int interrupted = 0;
  bool abandon = false;
  Share share;  // rank 0's own

  // The next batch [first, first + size) to hand out, under the lock.
  std::pair<int64_t, int64_t> TakeBatch() {
    const int64_t count = static_cast<int64_t>(payloads.size());
    if (abandon || next >= count) return {next, 0};
    const int64_t size =
        std::clamp<int64_t>((count - next) / (4 * static_cast<int64_t>(world_size)), 1, kMaxBatch);
    const int64_t first = next;
    next += size;
    return {first, size};
  }
};

// Rank 0's own share: batches taken from `shared` until none is left.
void ComputeShare(std::shared_ptr<Shared> shared) {
  for (;;) {
    std::pair<int64_t, int64_t> batch;
    {
      std::lock_guard lock(shared->mutex);
      batch = shared->TakeBatch();
    }
    if (batch.second == 0) return;
    for (int64_t i = batch.first; i < batch.first + batch.second; ++i) {
      std::string result;
      try {
        result = TimedWork(shared->work, shared->payloads[i], shared->share);
      } catch (...) {
        std::lock_guard lock(shared->mutex);
        shared->error = std::current_exception();
        return;
      }
      std::lock_guard lock(shared->mutex);
      if (const int signal = InterruptSignal(); signal != 0) {
        shared->interrupted = signal;
        return;
      }
      shared->results.emplace(i, std::move(result));
    }
  }
}

class MpiDistribution : public Distribution {
 public:
  int size() const override { return world_size; }
  bool is_root() const override { return world_rank == 0; }
  void Run(const WorkStream& stream) override {
    if (world_rank == 0) {
      RunRoot(stream);
    } else {
      RunOther(stream);
    }
  }

 private:
  static void RunRoot(const WorkStream& stream) {
    run_in_progress = true;
    auto shared = std::make_shared<Shared>();
    shared->payloads = stream.payloads;
    shared->work = stream.work;
    const int64_t count = static_cast<int64_t>(stream.payloads.size());
    std::thread own(ComputeShare, shared);
    std::map<int64_t, std::string> arrived;
    std::vector<Share> shares(static_cast<size_t>(world_size));
    int64_t emitted = 0;
    try {
      while (emitted < count) {
        bool progress = false;
        Message m;
        if (Poll(MPI_ANY_SOURCE, &m)) {
          progress = true;
          if (m.tag == kReady) {
            std::memcpy(&shares[m.source], m.bytes.data(), sizeof(Share));
            for (auto& item : Unpack(m.bytes.substr(sizeof(Share))))
              arrived.insert(std::move(item));
            Items batch;
            {
              std::lock_guard lock(shared->mutex);
              const auto [first, size] = shared->TakeBatch();
              for (int64_t i = first; i < first + size; ++i) {
                batch.emplace_back(i, shared->payloads[i]);
              }
            }
            if (!batch.empty()) Send(m.source, kBatch, Pack(batch));
          } else if (m.tag == kFailed) {
            throw RankFailed(BytesInt32(m.bytes),
                             fmt::format("rank {}: {}", m.source, m.bytes.substr(4)));
          } else if (m.tag == kInterrupted) {
            throw Interrupted(BytesInt32(m.bytes), stream.interrupted_where(emitted));
          }
        }
        {
          std::lock_guard lock(shared->mutex);
          if (shared->error) std::rethrow_exception(shared->error);
          if (shared->interrupted != 0) {
            throw Interrupted(shared->interrupted, stream.interrupted_where(emitted));
          }
          arrived.merge(shared->results);
        }
        for (auto at = arrived.find(emitted); at != arrived.end(); at = arrived.find(emitted)) {
          stream.emit(emitted, at->second);
          arrived.erase(at);
          ++emitted;
          progress = true;
        }
        if (const int signal = InterruptSignal(); signal != 0 && emitted < count) {
          // mpirun and srun send SIGTERM to every rank when one is lost.
          throw Interrupted(signal, stream.interrupted_where(emitted) +
                                        " (the job was stopped, or a rank was lost)");
        }
        if (!progress) std::this_thread::sleep_for(kPollPause);
      }
    } catch (...) {
      {
        std::lock_guard lock(shared->mutex);
        shared->abandon = true;
      }
      own.detach();  // it owns what it uses; MPI_Abort ends it
      throw;
    }
    own.join();
    shares[0] = shared->share;
    PrintShares(shares);
    for (int rank = 1; rank < world_size; ++rank) Send(rank, kFinish, Int32Bytes(0));
    run_in_progress = false;
    run_completed = true;
  }

  // Reports `tag` with `bytes` to rank 0 and waits for the end: rank 0
  // aborts the job.
  [[noreturn]] static void ReportAndWait(Tag tag, const std::string& bytes) {
    Send(0, tag, bytes);
    for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }

  static void RunOther(const WorkStream& stream) {
    Share share;
    const auto ready = [&share](const Items& results) {
      return std::string(reinterpret_cast<const char*>(&share), sizeof share) + Pack(results);
    };
    Send(0, kReady, ready({}));
    for (;;) {
      Message m;
      while (!Poll(0, &m)) {
        if (const int signal = InterruptSignal(); signal != 0) {
          ReportAndWait(kInterrupted, Int32Bytes(signal));
        }
        std::this_thread::sleep_for(kPollPause);
      }
      if (m.tag == kFinish) {
        const int status = BytesInt32(m.bytes);
        if (status != 0) throw QuietExit(status);
        return;
      }
      Items results;
      for (auto& [index, payload] : Unpack(m.bytes)) {
        std::string result;
        try {
          result = TimedWork(stream.work, payload, share);
        } catch (...) {
          const auto [status, text] = Describe(std::current_exception());
          ReportAndWait(kFailed, Int32Bytes(status) + text);
        }
        if (const int signal = InterruptSignal(); signal != 0) {
          ReportAndWait(kInterrupted, Int32Bytes(signal));
        }
        results.emplace_back(index, std::move(result));
      }
      Send(0, kReady, ready(results));
    }
  }
};

}  // namespace

bool BuiltWithMpi() { return true; }

namespace internal {

std::unique_ptr<Distribution> StartMpi() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  mpi_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &world_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world_size);
  if (world_rank != 0) {
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) {
      dup2(null, STDOUT_FILENO);
      dup2(null, STDERR_FILENO);
      close(null);
    }
  }
  if (world_size == 1) return nullptr;
  return std::make_unique<MpiDistribution>();
}

int FinishMpi(int status) {
  if (!mpi_started) return status;
  if (world_rank == 0 && run_in_progress) {
    std::fflush(stdout);
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, status);
  }
  if (world_rank == 0 && !run_completed) {
    for (int rank = 1; rank < world_size; ++rank) Send(rank, kFinish, Int32Bytes(status));
  }
  MPI_Finalize();
  return status;
}

}  // namespace internal
}  // namespace dpmsr
