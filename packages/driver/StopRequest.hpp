#pragma once
// SIGINT and SIGTERM ask the run to stop cleanly: it writes a checkpoint and exits, so --restart continues.
#include <Teuchos_Comm.hpp>

namespace fracas::driver {

void installStopHandlers();
// Collective: true on every rank if any rank received a signal.
bool stopRequested(const Teuchos::Comm<int>& comm);

}  // namespace fracas::driver
