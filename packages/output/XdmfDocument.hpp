#pragma once
// The XDMF description of fields.h5 that ParaView opens: a temporal collection with one grid per snapshot,
// all sharing the mesh datasets. See XdmfDocument.cpp for how each kind of field is shown.
#include "fracas/output/SnapshotLayout.hpp"

#include <string>
#include <vector>

namespace fracas {

// `h5File` is how the document names the HDF5 file (relative to the document itself).
std::string xdmfDocument(const std::string& h5File, long long numNodes, long long numElements,
                         const std::vector<SnapshotRecord>& snapshots);

}  // namespace fracas
