// lsgrain-liggghts: LIGGGHTS 3.8 with lsgrain's styles registered (issue 16). It behaves as the
// `liggghts` executable does (LIGGGHTS-PUBLIC 3.8.0 src/main.cpp: the same arguments -in, -var,
// -log, -echo, ..., the same SIGINT/SIGTERM and SIGUSR1 handlers: USR1 writes a restart), and
// adds pair_style lsgrain and fix lsgrain/nve (lib/lsgrain/liggghts/styles.h). One thread per
// rank for lsgrain's TBB code unless LSGRAIN_THREADS says otherwise (MPI ranks fill the cores).
//   mpirun -np N lsgrain-liggghts -in in.lsgrain
#include "lsgrain/liggghts/styles.h"

#include "input.h"
#include "lammps.h"
#include "signal_handling.h"

#include <mpi.h>
#include <tbb/global_control.h>

#include <csignal>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv)
{
    struct sigaction ia, ua;
    std::memset(&ia, 0, sizeof ia);
    std::memset(&ua, 0, sizeof ua);
    ia.sa_handler = LAMMPS_NS::SignalHandler::int_handler;
    sigaction(SIGINT, &ia, nullptr);
    sigaction(SIGTERM, &ia, nullptr);
    ua.sa_handler = LAMMPS_NS::SignalHandler::usr1_handler;
    sigaction(SIGUSR1, &ua, nullptr);
    const char* env = std::getenv("LSGRAIN_THREADS");
    const int threads = env && std::atoi(env) > 0 ? std::atoi(env) : 1;
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    MPI_Init(&argc, &argv);
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    lsgrain::registerLiggghtsStyles(lmp);
    lmp->input->file();
    delete lmp;
    MPI_Finalize();
    return 0;
}
