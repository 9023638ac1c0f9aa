target_sources(fracas PRIVATE ContactSurfaces.cpp TriangleSearch.cpp ContactModule.cpp ContactFactory.cpp)
