#include "fracas/MpiStart.hpp"

#include <cstdlib>
#include <initializer_list>

namespace fracas {

void preferLeanMpiSingleton() {
  // What Open MPI's, PMIx's and PMI's launchers (mpirun, srun) put in the environment of every process they start.
  for (const char* launched : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(launched) != nullptr) return;
  setenv("OMPI_MCA_ess_singleton_isolated", "1", /*overwrite=*/0);
  setenv("OMPI_MCA_pml", "ob1", /*overwrite=*/0);
}

}  // namespace fracas
