# The framework core: physics-free.
target_sources(fracas PRIVATE
  fracas/Parameters.cpp
  fracas/SceneNumbers.cpp
  fracas/StateRegistry.cpp
  fracas/RecordSchedule.cpp
  fracas/Discretization.cpp
  fracas/Material.cpp
  fracas/EnergyLedger.cpp
  fracas/Collectives.cpp
  fracas/Backend.cpp
  fracas/MpiStart.cpp
  fracas/ModuleRegistry.cpp
  fracas/ExplicitIntegrator.cpp
  fracas/MultiRateStep.cpp
  fracas/VerletUpdates.cpp
  fracas/LoopBatch.cpp
)
