#pragma once
// The order of elements and nodes in memory. Kernels read the nodes of an element or an interface; when those
// lie far apart in memory, every read waits on the cache. Two orders keep them close:
//  - elements along a space-filling curve (Morton order of their centroids, first cut across the axis along which
//    they spread most), so that neighbours in the mesh are neighbours in memory, and so are the interfaces between
//    them (ordered by element pair);
//  - nodes by first use in element order (the damage zone appends its node copies at the end of the node list,
//    far from the elements that use them).
#include "fracas/MeshData.hpp"

namespace fracas {

// Reorders the triangles of a freshly built mesh along the Morton curve of their centroids (stable, so ties keep
// their order). Only for a mesh that nothing refers to by element id yet: call it before any split.
void orderElementsAlongCurve(MeshData& mesh);

// Renumbers the nodes of `mesh` by first use in element order (nodes no element uses keep their relative order,
// after the others), in every list that names nodes. Element ids do not change.
void renumberNodesByFirstUse(MeshData& mesh);

}  // namespace fracas
