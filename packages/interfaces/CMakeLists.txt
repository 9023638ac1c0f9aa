target_sources(fracas PRIVATE DamageParameters.cpp)
