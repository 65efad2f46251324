// lsgrain asperity MESH -o OUT.ply: APSS curvature per vertex (asperity/apss_curvature.h) and the
// asperity radius r_a = 1/curvature, written as PLY vertex properties `curvature` and `r_a`.
#include "commands.h"
#include "arg_checks.h"
#include "options.h"
#include "terminal.h"

#include "lsgrain/asperity/apss_curvature.h"
#include "lsgrain/io/ply_scalars.h"
#include "lsgrain/io/staging_folder.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace lsgrain::cli {

void addAsperityCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("asperity", "APSS curvature per vertex (MeshLab's 'Colorize curvature (APSS)') and r_a = 1/curvature");
    struct Args {
        std::string input, out, kind = "mean";
        ApssOptions apss;
        ParticleArgs particle;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("input", args->input, "mesh file (STL, OBJ, PLY, OFF)")->required();
    cmd->add_option("-o,--out", args->out, "output PLY with vertex properties curvature (1/m or 1/m^2) and r_a (m)")->required();
    cmd->add_option("--curvature", args->kind, "mean (k1 + k2, 2/R on a sphere), gauss (k1 k2), k1 or k2")
        ->check(CLI::IsMember({"mean", "gauss", "k1", "k2"}))->capture_default_str();
    cmd->add_option("--filter-scale", args->apss.filterScale, "neighbourhood radius in units of each vertex's radius")->capture_default_str();
    cmd->add_option("--spherical-parameter", args->apss.sphericalParameter, "1: algebraic sphere, 0: plane")->capture_default_str();
    cmd->add_option("--projection-accuracy", args->apss.projectionAccuracy, "of the mean vertex radius")->capture_default_str();
    cmd->add_option("--max-iterations", args->apss.maxIterations, "projection iterations")->capture_default_str();
    args->particle.add(*cmd);
    cmd->callback([args] {
        validate(args->apss);
        args->particle.validate();
        const CurvatureKind kind = curvatureKind(args->kind);
        refuseOverwrite(args->out, {args->input});
        requireExtension(args->out, {".ply"}, "asperity writes PLY with per-vertex curvature and r_a");
        checkOutputFile(args->out);
        const LoadedMesh lm = loadMesh(args->input, args->particle.load(), printWarning);
        ApssCurvatures c;
        ProgressLine progress("asperity", 1);
        try {
            c = apssCurvatures(lm.mesh, args->apss, terminalCallbacks(progress));
        } catch (const Error& e) {
            throw Error(args->input + ": " + e.what());
        }
        std::vector<double> value(lm.mesh.vertices.size()), radius(value.size());
        std::size_t undefined = 0;
        for (std::size_t v = 0; v < value.size(); ++v) {
            value[v] = c.value(v, kind);
            radius[v] = 1.0 / value[v];  // signed; +-inf where flat
            undefined += !std::isfinite(value[v]);
        }
        writePlyWithScalars(args->out, lm.mesh, {{"curvature", value}, {"r_a", radius}}, "curvature");
        std::printf("lsgrain: %s: %zu vertices, mean vertex radius %.3g m, concave fraction %.3f%s; wrote %s\n",
                    args->input.c_str(), value.size(), c.meanRadius, concaveFraction(c),
                    undefined ? (", " + std::to_string(undefined) + " vertices undefined (NaN)").c_str() : "",
                    args->out.c_str());
    });
}

}  // namespace lsgrain::cli
