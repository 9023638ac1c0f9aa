#include "fracas/faults/CausalityGuard.hpp"

#include "fracas/Errors.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace fracas::faults {

CausalityGuard::CausalityGuard(std::vector<const FaultModule*> faults, double pWaveSpeed, double timeStep,
                               bool disturbedEverywhere) {
  std::vector<std::array<double, 2>> sources;
  double longest = 0.0;
  for (const FaultModule* f : faults) {
    const auto patch = f->nucleationPoints();
    sources.insert(sources.end(), patch.begin(), patch.end());
    for (const auto& p : f->points()) longest = std::max(longest, p.length);
  }
  active_ = !sources.empty() && !disturbedEverywhere;
  if (!active_) return;
  slack_ = 2.0 * longest / pWaveSpeed + timeStep;
  for (const FaultModule* f : faults) {
    Watched w{f, {}, 0};
    for (const auto& p : f->points()) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& s : sources) nearest = std::min(nearest, std::hypot(p.position[0] - s[0], p.position[1] - s[1]));
      w.earliest.push_back(nearest / pWaveSpeed);
    }
    watched_.push_back(std::move(w));
  }
}

void CausalityGuard::check(const Teuchos::Comm<int>& comm) {
  if (!active_) return;
  // Every rank counts the same records, so all skip together (no broadcast) when none is new.
  std::vector<Watched*> fresh;
  for (auto& w : watched_)
    if (w.fault->recordsTaken() != w.recordsSeen) {
      w.recordsSeen = w.fault->recordsTaken();
      fresh.push_back(&w);
    }
  if (fresh.empty()) return;
  std::string message;
  if (comm.getRank() == 0) {
    for (const Watched* wp : fresh) {
      const Watched& w = *wp;
      const auto& rupture = w.fault->latestRuptureTimes();
      size_t worst = rupture.size();
      double lead = 0.0;
      for (size_t k = 0; k < rupture.size(); ++k)
        if (rupture[k] >= 0.0 && w.earliest[k] - slack_ - rupture[k] > lead) {
          lead = w.earliest[k] - slack_ - rupture[k];
          worst = k;
        }
      if (worst == rupture.size() || !message.empty()) continue;
      const auto& p = w.fault->points()[worst].position;
      std::ostringstream why;
      why << w.fault->name() << " ruptured at (" << p[0] << ", " << p[1] << ") at t = " << rupture[worst]
          << " s, before the P wave from the nucleation patch could reach it (t = " << w.earliest[worst]
          << " s, less a slack of " << slack_ << " s for the smeared wave front): the front outruns c_p, a "
          << "numerical artefact: an unstable time step, or a slip-weakening distance far below what the mesh "
          << "resolves (see R0 / ds in --check: refine the fault or raise its Dc)";
      message = why.str();
    }
  }
  int length = static_cast<int>(message.size());
  Teuchos::broadcast(comm, 0, &length);
  if (length == 0) return;
  message.resize(length);
  Teuchos::broadcast(comm, 0, length, &message[0]);
  throw RunError(message);
}

}  // namespace fracas::faults
