#pragma once
// Moving one registered field between its owners and rank 0, in global order, for output and checkpoints.
#include "fracas/Discretization.hpp"
#include "fracas/StateRegistry.hpp"

#include <vector>

namespace fracas {

// Number of entities a field has in the whole mesh (1 for a Global field).
long long globalEntityCount(const Discretization& disc, Location where);

// Collective. The field's values on rank 0, entity-major in global order (for a Global field, rank 0's own
// values); empty on the other ranks. If `read` delivers the wrong number of values on any rank, every rank
// throws std::logic_error: that is a bug in the module that registered the field.
std::vector<double> gatherFieldToRoot(const Discretization& disc, const FieldEntry& field);

// Collective. Hands every rank its owned part of `rootValues` (given on rank 0, in global order; a Global
// field's values go to every rank) and calls the field's `write` with it.
void restoreFieldFromRoot(const Discretization& disc, const FieldEntry& field, const std::vector<double>& rootValues);

}  // namespace fracas
