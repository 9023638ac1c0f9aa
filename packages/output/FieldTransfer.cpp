#include "fracas/output/FieldTransfer.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <stdexcept>

namespace fracas {
namespace {

size_t ownedEntityCount(const Discretization& disc, Location where) {
  switch (where) {
    case Location::Node: return static_cast<size_t>(disc.numOwnedNodes());
    case Location::Element: return disc.ownedElements().extent(0);
    case Location::Global: return 1;
  }
  return 0;
}

}  // namespace

long long globalEntityCount(const Discretization& disc, Location where) {
  switch (where) {
    case Location::Node: return disc.numGlobalNodes();
    case Location::Element: return disc.numGlobalElements();
    case Location::Global: return 1;
  }
  return 0;
}

std::vector<double> gatherFieldToRoot(const Discretization& disc, const FieldEntry& field) {
  std::vector<double> owned;
  field.read(owned);
  const size_t expected = ownedEntityCount(disc, field.location) * field.numComponents();
  int wrongSize = owned.size() != expected ? 1 : 0, anyWrongSize = 0;
  Teuchos::reduceAll(*disc.comm(), Teuchos::REDUCE_MAX, wrongSize, Teuchos::outArg(anyWrongSize));
  if (anyWrongSize)
    throw std::logic_error("state field '" + field.name + "' delivered the wrong number of values");
  if (field.location == Location::Global) return disc.rank() == 0 ? owned : std::vector<double>{};
  return disc.gatherToRoot(field.location, field.numComponents(), owned);
}

void restoreFieldFromRoot(const Discretization& disc, const FieldEntry& field, const std::vector<double>& rootValues) {
  if (field.location == Location::Global) {
    std::vector<double> values(field.numComponents());
    if (disc.rank() == 0) values = rootValues;
    if (!values.empty())
      Teuchos::broadcast(*disc.comm(), 0, static_cast<int>(values.size()), values.data());
    field.write(values);
    return;
  }
  field.write(disc.scatterFromRoot(field.location, field.numComponents(), rootValues));
}

}  // namespace fracas
