#pragma once
// Scalar and ordinal types shared by every Fracas package, matching Debian's Tpetra instantiation
// (double, int local ordinals, long long global ordinals, default node).
#include <Tpetra_Map_decl.hpp>
#include <Tpetra_MultiVector_decl.hpp>

namespace fracas {

using LO = int;
using GO = long long;
using Node = Tpetra::Map<>::node_type;
using Map = Tpetra::Map<LO, GO, Node>;
using MultiVector = Tpetra::MultiVector<double, LO, GO, Node>;
using ExecSpace = Node::execution_space;
using MemSpace = Node::memory_space;

}  // namespace fracas
