# Mesh package tests; the round-trip test writes its mesh files with gmsh directly.
fracas_add_test(NAME test_mesh
  SOURCES
    GeneratedMeshTest.cpp
    MeshBroadcastTest.cpp
    MeshFileTest.cpp
    MeshInputErrorTest.cpp
    MeshQualityTest.cpp
    PartitionTest.cpp
    StructuredMeshTest.cpp
    ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
  LABELS unit mesh
  RANKS 1 2)
target_link_libraries(test_mesh PRIVATE Gmsh::Gmsh)

# Splitting the mesh along a fault line (duplicate nodes on the minus side).
fracas_add_test(NAME test_fault_split
  SOURCES
    test_fault_split.cpp
    ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
  LABELS unit mesh)

# Splitting the damage zone (every edge there a cohesive interface, triangles with their own nodes).
fracas_add_test(NAME test_damage_zone_split
  SOURCES
    test_damage_zone_split.cpp
    ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
  LABELS unit mesh)

# The memory order of the mesh: elements along a space-filling curve, nodes by first use.
fracas_add_test(NAME test_node_order
  SOURCES
    test_node_order.cpp
    ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
  LABELS unit mesh)

# Mesh realizations: other interior nodes, the same faults and sides.
fracas_add_test(NAME test_mesh_realization
  SOURCES
    test_mesh_realization.cpp
    ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
  LABELS unit mesh)
