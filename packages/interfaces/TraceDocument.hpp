#pragma once
// The XDMF description of traces.h5 (layout in TraceWriter.hpp) that ParaView opens: a temporal collection with
// one polyline grid per trace time, so both of ParaView's XDMF readers (Xdmf2 and Xdmf3) offer the trace times
// as time steps. A snapshot without traces is a grid of zero cells.
#include <string>
#include <vector>

namespace fracas::interfaces {

struct TraceSnapshot {
  long index = 0;  // NNNNNN in /snapshots/NNNNNN
  long step = 0;
  double time = 0.0;
  long long numTraces = 0;
};

// `h5File` is how the document names the HDF5 file (relative to the document itself).
std::string traceDocument(const std::string& h5File, const std::vector<TraceSnapshot>& snapshots);

}  // namespace fracas::interfaces
