// dpmsr: the command-line front end (cli/run_dpmsr.h). Every error in the
// input is reported as "error: FIELD: what is wrong" with exit status 2.
#include "cli/run_dpmsr.h"
#include "distributed/distribution.h"
#include "model/interrupt.h"
#include "model/out_of_memory.h"

int main(int argc, char** argv) {
  // MPI first (when launched by mpirun or srun): it installs handlers of
  // its own, which ours then replace.
  dpmsr::DistributedSession session;
  dpmsr::InstallInterruptHandlers();
  dpmsr::InstallOutOfMemoryHandlers();
  return session.Finish(dpmsr::RunDpmsr(argc, argv));
}
