target_sources(fracas PRIVATE DamageParameters.cpp InterfaceSet.cpp TraceDocument.cpp TraceWriter.cpp DamageZoneModule.cpp
                              DamageZoneFactory.cpp)
