#include "distributed/distribution.h"

#include <cstdlib>
#include <memory>
#include <string>
#include <utility>

#include "model/interrupt.h"

namespace dpmsr {
namespace {

// The distribution DistributedSession set up, null for a LocalDistribution.
std::unique_ptr<Distribution>& Started() {
  static std::unique_ptr<Distribution> started;
  return started;
}

}  // namespace

RankFailed::RankFailed(int status, const std::string& what)
    : std::runtime_error(what), status_(status) {}

QuietExit::QuietExit(int status) : std::runtime_error("ended by rank 0"), status_(status) {}

void LocalDistribution::Run(const WorkStream& stream) {
  const int64_t count = static_cast<int64_t>(stream.payloads.size());
  for (int64_t i = 0; i < count; ++i) {
    StopIfInterrupted([&] { return stream.interrupted_where(i); });
    stream.emit(i, stream.work(stream.payloads[i]));
  }
}

Distribution& CurrentDistribution() {
  static LocalDistribution local;
  if (Started()) return *Started();
  return local;
}

bool LaunchedByMpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
         std::getenv("PMI_RANK") != nullptr;
}

DistributedSession::DistributedSession() {
  if (LaunchedByMpi()) Started() = internal::StartMpi();
}

DistributedSession::~DistributedSession() = default;

int DistributedSession::Finish(int status) {
  if (!LaunchedByMpi()) return status;
  return internal::FinishMpi(status);
}

#ifndef DPMSR_HAVE_MPI
bool BuiltWithMpi() { return false; }

namespace internal {
std::unique_ptr<Distribution> StartMpi() { return nullptr; }
int FinishMpi(int status) { return status; }
}  // namespace internal
#endif

}  // namespace dpmsr
