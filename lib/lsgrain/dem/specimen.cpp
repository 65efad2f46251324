#include "lsgrain/dem/specimen.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <unordered_map>

namespace lsgrain {

std::vector<Body> randomSpecimen(const std::vector<std::shared_ptr<const Shape>>& shapes, const std::vector<int>& shapeOfBody,
                                 const SpecimenOptions& o)
{
    if (!(o.box > 0 && std::isfinite(o.box))) throw Error("specimen: the box side must be positive (m)");
    double rMax = 0;
    for (int s : shapeOfBody) {
        if (s < 0 || s >= int(shapes.size())) throw Error("specimen: shape index " + std::to_string(s) + " out of range");
        rMax = std::max(rMax, shapes[std::size_t(s)]->boundingRadius());
    }
    if (2 * rMax >= o.box) throw Error("specimen: the box (" + num(o.box) + " m) is smaller than a particle");
    std::mt19937_64 rng(o.seed);
    auto U = [&rng] { return double(rng() >> 11) * 0x1.0p-53; };
    const double cell = 2 * rMax;
    auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) { return (i & 0x1fffff) | ((j & 0x1fffff) << 21) | ((k & 0x1fffff) << 42); };
    std::unordered_map<std::int64_t, std::vector<int>> grid;
    std::vector<Body> out;
    std::vector<double> radius;
    double solid = 0;
    for (const int s : shapeOfBody) {
        const double r = shapes[std::size_t(s)]->boundingRadius();
        bool placed = false;
        for (long t = 0; t < o.triesPerBody && !placed; ++t) {
            const Eigen::Vector3d x = (Eigen::Vector3d(U(), U(), U()) * (o.box - 2 * r)).array() + (r - 0.5 * o.box);
            const std::int64_t ci = std::int64_t(std::floor(x.x() / cell)), cj = std::int64_t(std::floor(x.y() / cell)),
                               ck = std::int64_t(std::floor(x.z() / cell));
            bool free = true;
            for (int a = -1; a <= 1 && free; ++a)
                for (int b = -1; b <= 1 && free; ++b)
                    for (int c = -1; c <= 1 && free; ++c) {
                        const auto it = grid.find(key(ci + a, cj + b, ck + c));
                        if (it == grid.end()) continue;
                        for (int j : it->second)
                            if ((out[std::size_t(j)].x - x).norm() < r + radius[std::size_t(j)]) free = false;
                    }
            if (!free) continue;
            const double u1 = U(), u2 = 2 * M_PI * U(), u3 = 2 * M_PI * U();  // Shoemake 1992
            Body body;
            body.shape = s;
            body.x = x;
            body.q = Eigen::Quaterniond(std::sqrt(u1) * std::cos(u3), std::sqrt(1 - u1) * std::sin(u2), std::sqrt(1 - u1) * std::cos(u2),
                                        std::sqrt(u1) * std::sin(u3))
                         .normalized();
            grid[key(ci, cj, ck)].push_back(int(out.size()));
            out.push_back(body);
            radius.push_back(r);
            solid += shapes[std::size_t(s)]->volume();
            placed = true;
        }
        if (!placed)
            throw Error("specimen: no free place for particle " + std::to_string(out.size() + 1) + " of " + std::to_string(shapeOfBody.size()) +
                        " in a " + num(o.box) + " m box (solid fraction " + num(solid / (o.box * o.box * o.box)) + " reached): enlarge the box");
        if (o.progress && (out.size() % 1000 == 0 || out.size() == shapeOfBody.size())) o.progress(out.size(), shapeOfBody.size());
    }
    return out;
}

}  // namespace lsgrain
