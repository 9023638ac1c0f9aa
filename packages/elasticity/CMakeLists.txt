target_sources(fracas PRIVATE ElementFrequency.cpp ElasticityModule.cpp CstForces.cpp ElementRates.cpp GaussianPulse.cpp
                              ElasticityFactory.cpp)
