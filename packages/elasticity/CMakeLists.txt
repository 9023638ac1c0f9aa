target_sources(fracas PRIVATE ElementFrequency.cpp ElasticityModule.cpp CstForces.cpp GaussianPulse.cpp ElasticityFactory.cpp)
