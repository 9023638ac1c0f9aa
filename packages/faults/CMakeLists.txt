target_sources(fracas PRIVATE RuptureScales.cpp FaultParameters.cpp FaultNodes.cpp NucleationWeights.cpp FaultRecorder.cpp FaultModule.cpp
                              SplitNodeFault.cpp PenaltyFault.cpp InterfaceFault.cpp FaultFactory.cpp
                              CausalityGuard.cpp)
