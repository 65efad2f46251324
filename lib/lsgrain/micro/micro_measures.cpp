#include "lsgrain/micro/micro_measures.h"

#include <cstdio>

namespace lsgrain {

MicroMeasures microMeasures(const ContactSnapshot& s)
{
    return {contactSubnetworks(s), frictionMobilization(s), anisotropy(s)};
}

std::vector<std::pair<std::string, double>> microColumns(const ContactSnapshot& s, const MicroMeasures& m)
{
    const Subnetworks& sn = m.subnetworks;
    const Anisotropy& a = m.anisotropy;
    std::vector<std::pair<std::string, double>> c = {
        {"time_s", s.time}, {"step", double(s.step)}, {"stage", s.stage}, {"eps1", s.eps1}, {"contacts", m.friction.contacts},
        {"p_bodies_Pa", sn.p}, {"q_bodies_Pa", sn.q}, {"q_over_p_bodies", sn.p != 0 ? sn.q / sn.p : 0}, {"eq10_sum", sn.eq10()}, {"eq10_binned", sn.eq10Binned()}};
    for (const SubnetworkGroup& g : sn.groups) {
        char name[32];
        if (g.toDeg < 180) std::snprintf(name, sizeof name, "%g_%g", g.fromDeg, g.toDeg);
        else std::snprintf(name, sizeof name, "above_%g", g.fromDeg);
        c.insert(c.end(), {{std::string("qp_") + name, g.ratio()}, {std::string("w_") + name, g.weight}, {std::string("branches_") + name, g.branches}});
    }
    c.insert(c.end(), {{"I_m", m.friction.ratioOfMeans}, {"mean_ft_over_fn", m.friction.meanOfRatios}, {"sliding_fraction", m.friction.slidingFraction},
                       {"mean_fn_N", m.friction.meanNormalForce}, {"a_c", a.a_c}, {"a_n", a.a_n}, {"a_t", a.a_t}, {"a_cf", a.a_cf}, {"a_s", a.a_s},
                       {"anisotropy_sum", a.sum()}, {"abar_c", a.abar_c}, {"abar_n", a.abar_n}, {"abar_t", a.abar_t}, {"abar_l", a.abar_l}});
    return c;
}

std::string microCsvHeader()
{
    std::string h;
    for (const auto& [name, v] : microColumns(ContactSnapshot{}, microMeasures(ContactSnapshot{}))) h += (h.empty() ? "" : ",") + name;
    return h + "\n";
}

std::string microCsvRow(const ContactSnapshot& s, const MicroMeasures& m)
{
    std::string row;
    char buf[64];
    for (const auto& [name, v] : microColumns(s, m)) {
        std::snprintf(buf, sizeof buf, "%s%.9g", row.empty() ? "" : ",", v);
        row += buf;
    }
    return row + "\n";
}

}  // namespace lsgrain
