// dpmsr: the command-line front end (cli/run_dpmsr.h). Every error in the
// input is reported as "error: FIELD: what is wrong" with exit status 2.
#include "cli/run_dpmsr.h"
#include "model/interrupt.h"
#include "model/out_of_memory.h"

int main(int argc, char** argv) {
  dpmsr::InstallInterruptHandlers();
  dpmsr::InstallOutOfMemoryHandlers();
  return dpmsr::RunDpmsr(argc, argv);
}
