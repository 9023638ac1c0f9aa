#include "fracas/driver/EnergyLog.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

namespace fracas::driver {

EnergyLog::EnergyLog(const std::string& path, bool writes, long resumeAfterStep) : path_(path), writes_(writes) {
  if (!writes_) return;
  if (resumeAfterStep < 0) {
    std::ofstream(path_, std::ios::trunc);
    return;
  }
  std::ifstream in(path_);
  std::vector<std::string> kept;
  std::string line;
  while (std::getline(in, line)) {
    if (kept.empty()) {
      kept.push_back(line);  // header
      continue;
    }
    const long step = std::stol(line.substr(line.find(',') + 1));
    if (step <= resumeAfterStep) kept.push_back(line);
  }
  std::ofstream out(path_, std::ios::trunc);
  for (const auto& l : kept) out << l << "\n";
  headerWritten_ = !kept.empty();
}

namespace {
double scaleOf(const EnergyLedger& ledger, double initialTotal) {
  double scale = std::abs(initialTotal);
  for (const auto& name : ledger.names()) scale = std::max(scale, std::abs(ledger.value(name)));
  return scale;
}
}  // namespace

double EnergyLog::relativeBalanceError(const EnergyLedger& ledger, double initialTotal) {
  const double scale = scaleOf(ledger, initialTotal);
  return scale > 0.0 ? (ledger.total() - initialTotal) / scale : 0.0;
}

double EnergyLog::relativeEnergyError(const EnergyLedger& ledger, double initialTotal) {
  const double scale = scaleOf(ledger, initialTotal);
  return scale > 0.0 ? (std::abs(ledger.total() - initialTotal) + std::abs(ledger.residual())) / scale : 0.0;
}

void EnergyLog::append(long step, double time, const EnergyLedger& ledger, double initialTotal) {
  if (!writes_) return;
  std::ofstream out(path_, std::ios::app);
  if (!headerWritten_) {
    out << "time,step";
    for (const auto& name : ledger.names()) out << "," << name;
    out << ",balance,relative balance error\n";
    headerWritten_ = true;
  }
  out << std::setprecision(17) << time << "," << step;
  for (const auto& name : ledger.names()) out << "," << ledger.value(name);
  out << "," << ledger.total() << "," << relativeBalanceError(ledger, initialTotal) << "\n";
}

EnergyLedger EnergyLog::blend(const EnergyLedger& before, const EnergyLedger& after, double weight) {
  EnergyLedger row;
  for (const auto& name : after.names()) {
    const double a = before.value(name), b = after.value(name);
    row.add(name, after.kind(name), a + weight * (b - a));
  }
  return row;
}

}  // namespace fracas::driver
