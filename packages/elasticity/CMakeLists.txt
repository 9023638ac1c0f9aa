target_sources(fracas PRIVATE ElementFrequency.cpp ElasticityModule.cpp GaussianPulse.cpp ElasticityFactory.cpp)
