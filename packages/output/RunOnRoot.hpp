#pragma once
// File work is done by rank 0 alone, but every rank must leave a collective operation the same way: either
// all return, or all throw the same kind of error with the same message. Otherwise the ranks that did not
// see the failure would wait forever in the next collective call.
#include <Teuchos_Comm.hpp>

#include <functional>
#include <string>

namespace fracas {

// Collective. Runs `work` on rank 0 and broadcasts its outcome. Rank 0 rethrows its own exception; the other
// ranks throw InputError or RunError to match it (std::runtime_error for any other exception).
void runOnRoot(const Teuchos::Comm<int>& comm, const std::function<void()>& work);

// Collective. Gives every rank rank 0's `text`.
void broadcastFromRoot(const Teuchos::Comm<int>& comm, std::string& text);

}  // namespace fracas
