# Mesh package: builds the whole mesh on one rank (gmsh, structured grid or file), checks it, partitions it
# (METIS) and broadcasts it.
target_sources(fracas PRIVATE
  DamageZoneSplit.cpp
  MeshOrder.cpp
  MeshRealization.cpp
  EdgePaths.cpp
  FaultSplit.cpp
  GeneratedMesh.cpp
  GmshMesh.cpp
  GmshSession.cpp
  LineArrangement.cpp
  MeshBroadcast.cpp
  MeshBuilder.cpp
  MeshFileReader.cpp
  MeshQuality.cpp
  MeshSerialization.cpp
  MeshSettings.cpp
  Partition.cpp
  StructuredMesh.cpp
)
