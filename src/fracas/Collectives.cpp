#include "fracas/Collectives.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <mpi.h>

#include <numeric>
#include <stdexcept>

namespace fracas {

namespace {

// The raw communicator under a Teuchos one; MPI_COMM_SELF for a serial communicator.
MPI_Comm rawComm(const Teuchos::Comm<int>& comm) {
  if (const auto* mpi = dynamic_cast<const Teuchos::MpiComm<int>*>(&comm)) return (*mpi->getRawMpiComm())();
  if (comm.getSize() != 1) throw std::logic_error("allGatherV: a parallel communicator that is not MPI");
  return MPI_COMM_SELF;
}

template <class T>
std::vector<T> gatherV(const Teuchos::Comm<int>& comm, const std::vector<T>& mine, const std::vector<int>& counts,
                       MPI_Datatype type) {
  if (counts.size() != static_cast<size_t>(comm.getSize()) || counts[comm.getRank()] != static_cast<int>(mine.size()))
    throw std::logic_error("allGatherV: the counts do not match");
  std::vector<int> offsets(counts.size(), 0);
  std::partial_sum(counts.begin(), counts.end() - 1, offsets.begin() + 1);
  std::vector<T> all(offsets.back() + counts.back());
  MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), type, all.data(), counts.data(), offsets.data(), type,
                 rawComm(comm));
  return all;
}

}  // namespace

std::vector<int> allGatherCounts(const Teuchos::Comm<int>& comm, int mine) {
  std::vector<int> counts(comm.getSize());
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, rawComm(comm));
  return counts;
}

std::vector<double> allGatherV(const Teuchos::Comm<int>& comm, const std::vector<double>& mine,
                               const std::vector<int>& counts) {
  return gatherV(comm, mine, counts, MPI_DOUBLE);
}

std::vector<long long> allGatherV(const Teuchos::Comm<int>& comm, const std::vector<long long>& mine,
                                  const std::vector<int>& counts) {
  return gatherV(comm, mine, counts, MPI_LONG_LONG);
}

std::vector<double> allGatherV(const Teuchos::Comm<int>& comm, const std::vector<double>& mine) {
  return allGatherV(comm, mine, allGatherCounts(comm, static_cast<int>(mine.size())));
}

std::vector<long long> allGatherV(const Teuchos::Comm<int>& comm, const std::vector<long long>& mine) {
  return allGatherV(comm, mine, allGatherCounts(comm, static_cast<int>(mine.size())));
}

}  // namespace fracas
