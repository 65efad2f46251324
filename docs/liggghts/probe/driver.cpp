// Minimal LIGGGHTS driver: behaves like `liggghts` (passes argv through: -in, -var, -log ...)
#include <mpi.h>
#include <cstdio>
#include "lammps.h"
#include "input.h"
#include "force.h"
#include "signal_handling.h"
#include <csignal>
#include <cstring>
#ifdef WITH_PROBE
void lsgrain_register_styles(LAMMPS_NS::LAMMPS *lmp);   // defined in pair_lsgrain_probe.cpp
#endif
int main(int argc, char **argv) {
  // the same handlers as LIGGGHTS' main.cpp: SIGINT/SIGTERM -> quit cleanly, SIGUSR1 -> forced restart
  struct sigaction ia, ua; std::memset(&ia, 0, sizeof ia); std::memset(&ua, 0, sizeof ua);
  ia.sa_handler = LAMMPS_NS::SignalHandler::int_handler; sigaction(SIGINT, &ia, NULL); sigaction(SIGTERM, &ia, NULL);
  ua.sa_handler = LAMMPS_NS::SignalHandler::usr1_handler; sigaction(SIGUSR1, &ua, NULL);
  MPI_Init(&argc, &argv);
  LAMMPS_NS::LAMMPS *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  int rank; MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) std::printf("[driver] pair_map has %zu styles, 'gran' present: %d\n",
      lmp->force->pair_map->size(), (int)lmp->force->pair_map->count("gran"));
#ifdef WITH_PROBE
  lsgrain_register_styles(lmp);
#endif
  lmp->input->file();          // reads -in file (or stdin), like liggghts' main.cpp
  delete lmp;
  MPI_Finalize();
  return 0;
}
