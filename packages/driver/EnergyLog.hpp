#pragma once
// energy.csv: one row per energy interval with every ledger entry, the balance and its relative error.
#include "fracas/EnergyLedger.hpp"

#include <string>

namespace fracas::driver {

class EnergyLog {
 public:
  // On rank 0 only (others pass writes = false). With resumeAfterStep >= 0 keeps the rows up to that step.
  EnergyLog(const std::string& path, bool writes, long resumeAfterStep = -1);
  // `initialTotal` is the balance at the start of the run.
  void append(long step, double time, const EnergyLedger& ledger, double initialTotal);
  static double relativeBalanceError(const EnergyLedger& ledger, double initialTotal);
  // What a run is judged by: |balance error| plus the modules' quadrature residuals (which close the balance
  // but are errors all the same), over the same scale.
  static double relativeEnergyError(const EnergyLedger& ledger, double initialTotal);
  // Every entry as before + weight (after - before): a row at a time between two steps (RecordSchedule). The two
  // ledgers hold the same entries.
  static EnergyLedger blend(const EnergyLedger& before, const EnergyLedger& after, double weight);

 private:
  std::string path_;
  bool writes_;
  bool headerWritten_ = false;
};

}  // namespace fracas::driver
