// Speeds of Firey's flow (Eq. 3-6) for the voxels of one leaf, from a padded block of phi/dx
// (LeafBlocks::gather). Curvatures K (Eq. 4) and kappa = k1 + k2 (Eq. 5) by second-order central
// differences on the 19-point stencil, in float, one z-row of 8 voxels at a time so that the
// compiler vectorises it (needs -fno-math-errno -fno-trapping-math, which change no value). Internal to FireyFlow; units in the comments of FlowSpeedParams.
#pragma once
#include "lsgrain/abrasion/leaf_blocks.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace lsgrain {

struct FlowSpeedParams {
    float speedScale;   ///< b / dx^2 (m/s per unit of K dx^2)
    float dtScale;      ///< cfl dx^2 / b: own step of a voxel is dtScale / (w kappa), s
    float invDx;        ///< 1/dx, 1/m
    float plateau, cutoff;  ///< speed cutoff w(|d|): 1 up to plateau, 0 from cutoff (voxels)
    float cflBand;      ///< voxels with |d| <= this set the global step (voxels)
    bool extend;        ///< curvature at the foot of the normal instead of the voxel's own
};

/// For every voxel of the leaf (active bits in `mask`, 8 words of 64): speed (m/s, 0 where it does
/// not move), invGrad (1/|grad phi|, 1 where |grad phi| <= 0.1) and dtLimit (own stable step, s, of
/// stiff voxels outside the CFL band; +inf elsewhere). Returns max(w kappa) over the CFL band, 1/m,
/// and raises `vmax` to the largest speed there.
inline float flowSpeeds(const float* blk, const std::uint64_t* mask, const FlowSpeedParams& q, float* speed,
                        float* invGrad, float* dtLimit, float& vmax)
{
    constexpr int SX = LeafBlocks::SX, SY = LeafBlocks::SY;
    constexpr float inf = std::numeric_limits<float>::infinity();
    const float ramp = 1.0f / (q.cutoff - q.plateau), ext = q.extend ? 1.0f : 0.0f;
    float kmax = 0.0f;
    for (int x = 0; x < 8; ++x)
        for (int y = 0; y < 8; ++y) {
            const int o = (x << 6) | (y << 3);
            const unsigned bits = unsigned(mask[x] >> (y * 8)) & 0xffu;
            if (bits == 0) {
                std::fill_n(speed + o, 8, 0.0f);
                std::fill_n(invGrad + o, 8, 1.0f);
                std::fill_n(dtLimit + o, 8, inf);
                continue;
            }
            float on[8], km[8], vm[8];
            for (int z = 0; z < 8; ++z) on[z] = (bits >> z) & 1u ? 1.0f : 0.0f;
            const float* row = blk + (x + 1) * SX + (y + 1) * SY + 1;
            for (int z = 0; z < 8; ++z) {
                const float* p = row + z;
                const float c = p[0];
                const float px = 0.5f * (p[SX] - p[-SX]), py = 0.5f * (p[SY] - p[-SY]), pz = 0.5f * (p[1] - p[-1]);
                const float pxx = p[SX] - 2 * c + p[-SX], pyy = p[SY] - 2 * c + p[-SY], pzz = p[1] - 2 * c + p[-1];
                const float pxy = 0.25f * (p[SX + SY] - p[SX - SY] - p[-SX + SY] + p[-SX - SY]);
                const float pxz = 0.25f * (p[SX + 1] - p[SX - 1] - p[-SX + 1] + p[-SX - 1]);
                const float pyz = 0.25f * (p[SY + 1] - p[SY - 1] - p[-SY + 1] + p[-SY - 1]);
                const float x2 = px * px, y2 = py * py, z2 = pz * pz, g2 = x2 + y2 + z2;
                // Eq. 4 and Eq. 5 numerators
                const float kn = x2 * (pyy * pzz - pyz * pyz) + y2 * (pxx * pzz - pxz * pxz) +
                                 z2 * (pxx * pyy - pxy * pxy) +
                                 2 * (px * py * (pxz * pyz - pxy * pzz) + px * pz * (pxy * pyz - pxz * pyy) +
                                      py * pz * (pxy * pxz - pyz * pxx));
                const float hn = x2 * (pyy + pzz) + y2 * (pxx + pzz) + z2 * (pxx + pyy) -
                                 2 * (px * py * pxy + px * pz * pxz + py * pz * pyz);
                const float g = std::sqrt(std::max(g2, 1e-12f)), r = 1.0f / g, r2 = r * r;
                const float K = kn * (r2 * r2), kap = hn * (r2 * r);
                const float ig = g > 0.1f ? r : 1.0f;
                const float d = c * ig, a = std::abs(d);  // distance to the surface, voxels
                const float t = std::min(std::max((q.cutoff - a) * ramp, 0.0f), 1.0f);
                const float w = t * t * (3.0f - 2.0f * t);
                // Offset surfaces of a distance field have k_i / (1 - d k_i): the zero surface's
                // K and kappa at the foot of the normal (exact for a distance field).
                const float inv = 1.0f / std::max(1.0f - ext * (d * kap - d * d * K), 0.25f);
                const float K0 = K * inv, kap0 = std::max(kap - ext * 2.0f * d * K, 0.0f) * inv;
                // Eq. 6: active, K > 0 and kappa > 0 (one comparison of a min, which the vectoriser keeps)
                const bool move = std::min(std::min(std::min(on[z] - 0.5f, g2 - 1e-12f), std::min(w, K)), kap) > 0.0f;
                const float kw = move ? w * kap0 * q.invDx : 0.0f;
                const float lim = q.dtScale / (move ? kw : 1.0f);
                const bool inBand = a <= q.cflBand;
                const float v = move ? q.speedScale * K0 * w * g : 0.0f;
                speed[o + z] = v;
                vm[z] = inBand ? v : 0.0f;
                invGrad[o + z] = ig;
                // The step is set by the surface region; stiffer voxels farther out (sharp inner
                // offsets, medial axis) take their own stable step.
                dtLimit[o + z] = inBand | !move ? inf : lim;
                km[z] = inBand ? kw : 0.0f;
            }
            for (int z = 0; z < 8; ++z) {
                kmax = std::max(kmax, km[z]);
                vmax = std::max(vmax, vm[z]);
            }
        }
    return kmax;
}

}  // namespace lsgrain
