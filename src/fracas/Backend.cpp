#include "fracas/Backend.hpp"

#include "fracas/Types.hpp"

namespace fracas {

BackendInfo backend() { return {ExecSpace::name(), ExecSpace::concurrency()}; }

std::string describe(const BackendInfo& info) {
  return info.space + ", " + std::to_string(info.threads) + (info.threads == 1 ? " thread" : " threads");
}

}  // namespace fracas
