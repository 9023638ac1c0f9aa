target_sources(fracas PRIVATE ElementFrequency.cpp ElasticityModule.cpp CstForces.cpp ElementRates.cpp DirectCorners.cpp GaussianPulse.cpp
                              ElasticityFactory.cpp)
