#pragma once
// Variable-length gathers to every rank, for modules that replicate a small, changing set of values (the contact
// search's active surfaces). Rank-major order: rank 0's values first.
#include <Teuchos_Comm.hpp>

#include <vector>

namespace fracas {

std::vector<double> allGatherV(const Teuchos::Comm<int>& comm, const std::vector<double>& mine);
std::vector<long long> allGatherV(const Teuchos::Comm<int>& comm, const std::vector<long long>& mine);
// With the counts already known (allGatherCounts): one collective instead of two.
std::vector<double> allGatherV(const Teuchos::Comm<int>& comm, const std::vector<double>& mine,
                               const std::vector<int>& counts);
std::vector<long long> allGatherV(const Teuchos::Comm<int>& comm, const std::vector<long long>& mine,
                                  const std::vector<int>& counts);
// How many values each rank contributes.
std::vector<int> allGatherCounts(const Teuchos::Comm<int>& comm, int mine);

}  // namespace fracas
