target_sources(fracas PRIVATE BoundaryGeometry.cpp BoundaryModules.cpp BoundaryFactory.cpp)
