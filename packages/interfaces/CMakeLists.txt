target_sources(fracas PRIVATE DamageParameters.cpp InterfaceSet.cpp InterfaceForces.cpp TraceDocument.cpp TraceWriter.cpp DamageZoneModule.cpp
                              DamageZoneFactory.cpp)
