#include "fracas/driver/StopRequest.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <csignal>

namespace fracas::driver {

namespace {
volatile std::sig_atomic_t signalled = 0;
extern "C" void onStopSignal(int) { signalled = 1; }
}  // namespace

void installStopHandlers() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

bool stopRequested(const Teuchos::Comm<int>& comm) {
  int local = signalled ? 1 : 0, any = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 1, &local, &any);
  return any != 0;
}

}  // namespace fracas::driver
