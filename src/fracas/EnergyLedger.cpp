#include "fracas/EnergyLedger.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <stdexcept>

namespace fracas {

void EnergyLedger::add(const std::string& name, EnergyKind kind, double value) {
  auto it = entries_.find(name);
  if (it == entries_.end()) {
    entries_.emplace(name, Entry{kind, value});
    order_.push_back(name);
  } else {
    if (it->second.kind != kind) throw std::logic_error("energy entry '" + name + "' added with two kinds");
    it->second.value += value;
  }
}

void EnergyLedger::sumOverRanks(const Teuchos::Comm<int>& comm) {
  std::vector<double> local, global(order_.size());
  for (const auto& name : order_) local.push_back(entries_.at(name).value);
  if (local.empty()) return;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(local.size()), local.data(), global.data());
  for (size_t i = 0; i < order_.size(); ++i) entries_.at(order_[i]).value = global[i];
}

double EnergyLedger::total() const {
  double sum = 0.0;
  for (const auto& [name, e] : entries_) sum += e.kind == EnergyKind::Input ? -e.value : e.value;
  return sum;
}

double EnergyLedger::residual() const {
  double sum = 0.0;
  for (const auto& [name, e] : entries_)
    if (e.kind == EnergyKind::Residual) sum += e.value;
  return sum;
}

double EnergyLedger::value(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? 0.0 : it->second.value;
}

}  // namespace fracas
