target_sources(fracas PRIVATE SceneSettings.cpp TimeStepChoice.cpp BuiltinModules.cpp Scene.cpp StopRequest.cpp
                              EnergyLog.cpp RunLoop.cpp ParameterDocs.cpp)
