#pragma once
// The energy budget. Modules add this rank's share of each entry; the driver sums over ranks. The balance is
// stored + dissipated - work input = constant (the value at the start).
#include <Teuchos_Comm.hpp>

#include <map>
#include <string>
#include <vector>

namespace fracas {

enum class EnergyKind {
  Stored,     // kinetic, strain
  Dissipated, // absorbed at boundaries, viscous damping, friction, fracture
  Input,      // work of external loads
  Residual    // what a module's time quadrature of its work leaves over once stored and dissipated energy are
              // taken from its laws: it closes the books like a dissipation, but it is an error, and the driver
              // counts it as one when it judges a run's stability
};

class EnergyLedger {
 public:
  void add(const std::string& name, EnergyKind kind, double value);
  // Sums every entry over ranks (collective; every rank must hold the same entry names).
  void sumOverRanks(const Teuchos::Comm<int>& comm);
  double total() const;     // stored + dissipated + residual - input
  double residual() const;  // the sum of the Residual entries
  const std::vector<std::string>& names() const { return order_; }
  double value(const std::string& name) const;
  EnergyKind kind(const std::string& name) const { return entries_.at(name).kind; }

 private:
  struct Entry {
    EnergyKind kind;
    double value;
  };
  std::map<std::string, Entry> entries_;
  std::vector<std::string> order_;
};

}  // namespace fracas
