#pragma once
// Before MPI starts. A process that no launcher started (no mpirun, no srun) is an MPI singleton of one rank, for
// which Open MPI by default forks a supporting daemon (orted, needed only by MPI_Comm_spawn, which Fracas never
// calls) and initialises its network transport (UCX probes every device), though one rank sends nothing: on this
// project's machines the two took 0.3-0.45 s of a quick scene's 1.0-1.1 s (docs/performance.md, "Set-up").
namespace fracas {

// For a singleton: Open MPI without the daemon (OMPI_MCA_ess_singleton_isolated=1) and with its in-process
// point-to-point layer (OMPI_MCA_pml=ob1). Changes nothing where a launcher started the process (its ranks talk,
// and the site's transport is the one to use) or where the user set the variable (the user's choice wins);
// other MPI implementations do not read these variables. Call before MPI_Init (Tpetra::ScopeGuard).
void preferLeanMpiSingleton();

}  // namespace fracas
