// lsgrain-liggghts: LIGGGHTS 3.8 with lsgrain's styles registered.
//   mpirun -np N lsgrain-liggghts -in in.script ...     as the `liggghts` executable (LIGGGHTS-PUBLIC
//       3.8.0 src/main.cpp): the same arguments (-in, -var, -log, -echo, ...) and signal handlers
//       (SIGINT/SIGTERM end the run, SIGUSR1 writes a restart), plus pair_style lsgrain, fix
//       lsgrain/nve and fix lsgrain/walls (lib/lsgrain/liggghts/styles.h);
//   mpirun -np N lsgrain-liggghts triaxial CONFIG --out DIR [--resume]
//       lsgrain's triaxial test (docs/triaxial.md) with LIGGGHTS stepping the bodies over the N
//       ranks (lib/lsgrain/liggghts/liggghts_engine.h): the same outputs as `lsgrain triaxial`;
//       SIGUSR1 to mpirun writes a checkpoint (checkpoint.bin and liggghts/restart_STEP.bin) and
//       stops; --resume goes on, bit-identically (docs/scale-out.md);
//   mpirun -np N lsgrain-liggghts study triaxial CONFIG --out DIR [--resume]
//       the paper's study (docs/study_triaxial.md), every level's triaxial test on LIGGGHTS.
// One thread per rank for lsgrain's TBB code unless LSGRAIN_THREADS says otherwise.
#include "lsgrain/liggghts/collective.h"
#include "lsgrain/liggghts/liggghts_engine.h"
#include "lsgrain/liggghts/styles.h"

#include "lsgrain/error.h"
#include "lsgrain/progress_printer.h"
#include "lsgrain/study/triaxial_study.h"
#include "lsgrain/triaxial/triaxial_config.h"
#include "lsgrain/triaxial/run_estimate.h"
#include "lsgrain/triaxial/triaxial_run.h"

#include "input.h"
#include "lammps.h"
#include "signal_handling.h"

#include <mpi.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

namespace {

const char* const kHelp =
    "lsgrain-liggghts: LIGGGHTS-PUBLIC 3.8 with lsgrain's styles (pair_style lsgrain, fix lsgrain/nve,\n"
    "fix lsgrain/walls; docs/scale-out.md)\n"
    "\n"
    "usage:\n"
    "  mpirun -np N lsgrain-liggghts triaxial CONFIG --out DIR [--resume]\n"
    "      lsgrain's triaxial test (docs/triaxial.md) stepped by LIGGGHTS over the N ranks;\n"
    "      kill -USR1 <mpirun>: checkpoint and stop; --resume goes on\n"
    "  mpirun -np N lsgrain-liggghts study triaxial CONFIG --out DIR [--resume]\n"
    "      the paper's study (docs/study_triaxial.md), every level's test on LIGGGHTS\n"
    "  mpirun -np N lsgrain-liggghts [LIGGGHTS flags] [< in.script]\n"
    "      the liggghts executable: a LIGGGHTS input script with lsgrain's styles\n"
    "  lsgrain-liggghts --help      this text\n"
    "\n"
    "LIGGGHTS's own flags (its -h lists them with the compiled styles):\n"
    "  -echo none/screen/log/both (-e)   -in FILE (-i)   -help (-h)   -log none/FILE (-l)\n"
    "  -nocite (-nc)   -partition SIZES (-p)   -plog BASE (-pl)   -pscreen BASE (-ps)\n"
    "  -reorder SPECS (-r)   -screen none/FILE (-sc)   -var NAME VALUE (-v)\n"
    "\n"
    "LSGRAIN_THREADS: TBB threads per rank for lsgrain's code (default 1).\n";

volatile std::sig_atomic_t gStop = 0;
void onStop(int) { gStop = 1; }

struct ProtocolArgs {
    bool study = false, resume = false, help = false;
    std::string config, out;
    double progressEvery = 60;  // seconds between progress lines in a log (stderr not a terminal); 0: none
};

// `triaxial CONFIG --out DIR [--resume]` or `study triaxial CONFIG --out DIR [--resume]`; returns
// the usage error ("" when none).
std::string parseProtocolArgs(int argc, char** argv, ProtocolArgs& a)
{
    a.study = std::strcmp(argv[1], "study") == 0;
    int k = 2;
    if (a.study && (argc < 3 || std::strcmp(argv[2], "triaxial") != 0)) return "usage: lsgrain-liggghts study triaxial CONFIG --out DIR [--resume]";
    if (a.study) k = 3;
    for (; k < argc; ++k) {
        const std::string w = argv[k];
        if (w == "--help" || w == "-h") {
            a.help = true;
            return "";
        }
        if ((w == "--out" || w == "-o") && k + 1 < argc) a.out = argv[++k];
        else if (w == "--resume") a.resume = true;
        else if (w == "--progress-every" && k + 1 < argc) {
            char* end = nullptr;
            a.progressEvery = std::strtod(argv[++k], &end);
            if (end == argv[k] || *end || !(a.progressEvery >= 0 && a.progressEvery <= 1e7))
                return "--progress-every: seconds in [0, 1e7], got '" + std::string(argv[k]) + "'";
        }
        else if (a.config.empty() && w[0] != '-') a.config = w;
        else return "unknown argument '" + w + "'";
    }
    if (a.config.empty() || a.out.empty())
        return std::string("usage: lsgrain-liggghts ") + (a.study ? "study triaxial" : "triaxial") + " CONFIG --out DIR [--resume] [--progress-every SECONDS]";
    return "";
}

// Rank 0's part: the run or the study, LIGGGHTS stepping over every rank.
int runOnLeader(const ProtocolArgs& a, const lsgrain::TriaxialConfig& c, const lsgrain::TriaxialStudyConfig& sc)
{
    lsgrain::LiggghtsEngineSeries series(MPI_COMM_WORLD, lsgrain::liggghtsEngineOptions(c));  // however rank 0 leaves, its destructor ends the followers
    auto engine = [&series] { return series.next(); };
    try {
        lsgrain::Callbacks cb;
        cb.stop = [] { return gStop != 0; };
        cb.warn = [](const std::string& w) { std::fprintf(stderr, "lsgrain-liggghts: warning: %s\n", w.c_str()); };
        lsgrain::ProgressPrinter printer(stderr, lsgrain::ProgressPrinter::isTerminal(stderr), {a.progressEvery, 2.0, "lsgrain-liggghts: "});
        cb.progress = printer.callback();
        int ranks = 1;
        MPI_Comm_size(MPI_COMM_WORLD, &ranks);
        const auto t0 = std::chrono::steady_clock::now();
        if (a.study) {
            const lsgrain::TriaxialStudyResult r = lsgrain::runTriaxialStudy(sc, a.out, a.resume, cb, engine);
            printer.finish();
            std::printf("study (LIGGGHTS, %d ranks): %zu levels in %.1f s; %s/levels.csv\n", ranks, r.rows.size(),
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), a.out.c_str());
            return 0;
        }
        lsgrain::TriaxialSetup setup;
        setup.engine = engine();
        lsgrain::TriaxialRun run(c, a.out, a.resume, cb, setup);
        const long s0 = run.status().steps;
        run.run(cb);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const lsgrain::TriaxialResult r = run.result();
        printer.finish();
        std::printf("triaxial (LIGGGHTS, %d ranks): e0 %.4f, phi_peak %.2f deg, done at step %ld (%ld steps in %.1f s: %.0f particle-steps/s with %zu particles); "
                    "%s/summary.json\n",
                    ranks, r.e0, r.phiPeakDeg, run.status().steps, run.status().steps - s0, wall,
                    wall > 0 ? double(run.simulation().bodies().size()) * double(run.status().steps - s0) / wall : 0.0,
                    run.simulation().bodies().size(), a.out.c_str());
        return 0;
    } catch (const lsgrain::Interrupted& e) {
        std::fprintf(stderr, "lsgrain-liggghts: interrupted: %s\n", e.what());  // the printer closed its line
        return 130;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lsgrain-liggghts: error: %s\n", e.what());
        return 1;
    }
}

// The protocol subcommands: rank 0 reads the config and leads, the other ranks serve its engines.
int runProtocol(int argc, char** argv, int rank)
{
    ProtocolArgs a;
    std::string error = parseProtocolArgs(argc, argv, a);
    if (a.help) {
        if (rank == 0) std::fputs(kHelp, stdout);
        return 0;
    }
    lsgrain::TriaxialConfig c;
    lsgrain::TriaxialStudyConfig sc;
    if (error.empty())  // rank 0 reads the config; its message is the one printed
        error = lsgrain::firstFailure(MPI_COMM_WORLD, [&] {
            if (rank != 0) return;
            if (a.study) sc = lsgrain::readTriaxialStudyConfig(a.config), c = sc.triaxial;
            else c = lsgrain::readTriaxialConfig(a.config), lsgrain::checkRunFolder(a.out, a.resume);
        });
    if (!error.empty()) {
        if (rank == 0) std::fprintf(stderr, "lsgrain-liggghts: error: %s\n", error.c_str());
        return 1;
    }
    // SIGUSR1 (mpirun forwards it: `kill -USR1 <mpirun>`, Slurm's --signal=USR1@120), SIGINT or
    // SIGTERM: the leader writes a checkpoint and ends the followers, which ignore the signals.
    // (mpirun itself ends the job soon after a Ctrl-C: the last periodic checkpoint remains.)
    for (int sig : {SIGINT, SIGTERM, SIGUSR1}) std::signal(sig, rank == 0 ? onStop : SIG_IGN);
    if (rank != 0) {
        lsgrain::LiggghtsEngineSeries::serve(MPI_COMM_WORLD);
        return 0;
    }
    return runOnLeader(a, c, sc);
}

}  // namespace

int main(int argc, char** argv)
{
    const char* env = std::getenv("LSGRAIN_THREADS");
    const int threads = env && std::atoi(env) > 0 ? std::atoi(env) : 1;
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "help") == 0)) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    // LIGGGHTS takes only flags; a word that is none of our subcommands is a mistyped one (LIGGGHTS
    // itself would answer "Invalid command-line argument" with its source line).
    if (argc > 1 && argv[1][0] != '-' && std::strcmp(argv[1], "triaxial") != 0 && std::strcmp(argv[1], "study") != 0) {
        std::fprintf(stderr, "lsgrain-liggghts: error: unknown subcommand '%s' (triaxial, study triaxial; see --help)\n", argv[1]);
        return 1;
    }
    if (argc > 1 && std::strncmp(argv[1], "--", 2) == 0) {
        std::fprintf(stderr, "lsgrain-liggghts: error: unknown option '%s' (LIGGGHTS's flags take one dash; see --help)\n", argv[1]);
        return 1;
    }
    if (argc > 1 && (std::strcmp(argv[1], "triaxial") == 0 || std::strcmp(argv[1], "study") == 0)) {
        MPI_Init(&argc, &argv);
        int rank = 0;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        const int rc = runProtocol(argc, argv, rank);
        MPI_Finalize();
        return rc;
    }
    struct sigaction ia, ua;
    std::memset(&ia, 0, sizeof ia);
    std::memset(&ua, 0, sizeof ua);
    ia.sa_handler = LAMMPS_NS::SignalHandler::int_handler;
    sigaction(SIGINT, &ia, nullptr);
    sigaction(SIGTERM, &ia, nullptr);
    ua.sa_handler = LAMMPS_NS::SignalHandler::usr1_handler;
    sigaction(SIGUSR1, &ua, nullptr);
    MPI_Init(&argc, &argv);
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    lsgrain::registerLiggghtsStyles(lmp);
    lmp->input->file();
    delete lmp;
    MPI_Finalize();
    return 0;
}
