// Options shared by the subcommands that turn meshes into level sets.
#pragma once
#include "lsgrain/mesh/load_mesh.h"
#include "lsgrain/particle_options.h"

#include <CLI/CLI.hpp>

namespace lsgrain::cli {

struct ParticleArgs {
    std::string units = "m";
    ParticleOptions particle;
    double strayFraction = 0.01;

    void add(CLI::App& app)
    {
        app.add_option("--units", units, "length unit of the input coordinates: m, cm or mm")
            ->check(CLI::IsMember({"m", "cm", "mm"}))->capture_default_str();
        app.add_option("--resolution,-N", particle.resolution, "voxels per equivalent diameter D_eq (8..1000)")
            ->capture_default_str();
        app.add_option("--half-width", particle.halfWidthVoxels, "narrow-band half-width, voxels (3..20)")
            ->capture_default_str();
        app.add_option("--density", particle.density, "particle density, kg/m^3")->capture_default_str();
        app.add_option("--stray-shell-fraction", strayFraction,
                       "drop shells outside the main body below this fraction of its volume")
            ->capture_default_str();
    }
    /// Every particle option checked up front (lsgrain::Error naming the bad one).
    void validate() const
    {
        lsgrain::validate(particle);
        lsgrain::validate(load().clean);
    }
    MeshLoadOptions load() const
    {
        MeshLoadOptions o;
        o.units = parseLengthUnit(units);
        o.clean.strayShellFraction = strayFraction;
        return o;
    }
};

}  // namespace lsgrain::cli
