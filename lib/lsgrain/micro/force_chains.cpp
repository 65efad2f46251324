#include "lsgrain/micro/force_chains.h"

#include "lsgrain/io/vtp_file.h"

#include <cstdint>
#include <vector>

namespace lsgrain {

void writeForceChains(const ContactSnapshot& s, const std::string& path)
{
    double sum = 0;
    int n = 0;
    for (const ContactSample& c : s.contacts)
        if (!c.withWall()) sum += c.fn.norm(), ++n;
    const double mean = n > 0 && sum > 0 ? sum / n : 1;
    std::vector<double> xyz, fn, ratio;
    std::vector<std::int64_t> conn, offs;
    for (const ContactSample& c : s.contacts) {
        if (c.withWall()) continue;
        for (const Eigen::Vector3d* r : {&c.ra, &c.rb}) {
            const Eigen::Vector3d x = c.point - *r;  // the body's centroid
            const std::int64_t base = std::int64_t(xyz.size() / 3);
            xyz.insert(xyz.end(), {x.x(), x.y(), x.z(), c.point.x(), c.point.y(), c.point.z()});
            conn.insert(conn.end(), {base, base + 1});
            offs.push_back(std::int64_t(conn.size()));
            fn.push_back(c.fn.norm()), ratio.push_back(c.fn.norm() / mean);
        }
    }
    VtpFile f;
    f.points(std::move(xyz));
    f.lines(std::move(conn), std::move(offs));
    f.cellData("normal_force_N", std::move(fn));
    f.cellData("fn_over_mean", std::move(ratio));
    f.write(path);
}

}  // namespace lsgrain
