// lsgrain generate --out DIR: synthetic ballast-like particles (our own generator) as meshes.
#include "commands.h"
#include "terminal.h"

#include "lsgrain/generate/ballast_generator.h"
#include "lsgrain/mesh/save_mesh.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace lsgrain::cli {

void addGenerateCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("generate", "write synthetic ballast-like particles (random convex polyhedra, subdivided and roughened)");
    struct Args {
        BallastOptions o;
        std::string out, format = "stl", prefix = "ballast_";
        double dMinMm = 22.4, dMaxMm = 63.0;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("--out,-o", args->out, "output folder")->required();
    cmd->add_option("--count,-n", args->o.count, "number of particles")->capture_default_str()->check(CLI::Range(1, 100000));
    cmd->add_option("--seed", args->o.seed, "random seed")->capture_default_str();
    cmd->add_option("--d-min", args->dMinMm, "smallest equivalent diameter, mm")->capture_default_str();
    cmd->add_option("--d-max", args->dMaxMm, "largest equivalent diameter, mm")->capture_default_str();
    cmd->add_option("--planes", args->o.planes, "cutting planes per particle")->capture_default_str();
    cmd->add_option("--subdivisions", args->o.subdivisions, "face subdivisions (x4 triangles each)")->capture_default_str();
    cmd->add_option("--roughness", args->o.roughness, "surface perturbation, fraction of D_eq")->capture_default_str();
    cmd->add_option("--format", args->format, "mesh format: stl, obj or ply")->check(CLI::IsMember({"stl", "obj", "ply"}))->capture_default_str();
    cmd->add_option("--prefix", args->prefix, "file name prefix")->capture_default_str();
    cmd->callback([args] {
        // The prefix names files inside --out: a separator would write elsewhere (../x) or into
        // a folder that does not exist (a/b).
        if (args->prefix.find_first_of("/\\") != std::string::npos || args->prefix == "." || args->prefix == "..")
            throw Error("--prefix '" + args->prefix + "': a file-name prefix, not a path (no '/'; the folder is --out)");
        args->o.dMin = args->dMinMm * 1e-3;
        args->o.dMax = args->dMaxMm * 1e-3;
        const auto particles = generateBallast(args->o);
        std::filesystem::create_directories(args->out);
        ProgressLine progress("generate", particles.size());
        for (std::size_t i = 0; i < particles.size(); ++i) {
            throwIfInterrupted();
            char name[64];
            std::snprintf(name, sizeof name, "%s%03zu.%s", args->prefix.c_str(), i, args->format.c_str());
            saveMesh(particles[i].mesh, (std::filesystem::path(args->out) / name).string(), std::string("lsgrain generated ") + name + ", metres");
            progress.step(name);
        }
        std::cerr << "lsgrain: wrote " << particles.size() << " particles to " << args->out << "\n";
    });
}

}  // namespace lsgrain::cli
