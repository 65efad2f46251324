// MicroMeasures: every micromechanical measure of one contact snapshot (paper section 5), and the table
// row they make (micro.csv, written by the triaxial run as it goes and by analyzeRun afterwards).
#pragma once
#include "lsgrain/micro/contact_snapshot.h"
#include "lsgrain/micro/fabric.h"
#include "lsgrain/micro/friction_mobilization.h"
#include "lsgrain/micro/subnetworks.h"

#include <string>
#include <utility>
#include <vector>

namespace lsgrain {

struct MicroMeasures {
    Subnetworks subnetworks;          ///< Eq. 8-10, 8 groups of 10 deg
    FrictionMobilization friction;    ///< section 5.3
    Anisotropy anisotropy;            ///< Eq. 11
};

MicroMeasures microMeasures(const ContactSnapshot& s);

/// Every column of a micro.csv row, named with its unit, for a snapshot (time, step, stage, eps1
/// from it): p, q, q/p, Eq. 10's sum, per group q^j/p^j, w^j and branch count, I_m, the mean
/// f_t/f_n, sliding fraction, mean f_n, a_c, a_n, a_t, a_cf, a_s and their sum, abar_*.
std::vector<std::pair<std::string, double>> microColumns(const ContactSnapshot& s, const MicroMeasures& m);
/// CSV header and one row of those columns.
std::string microCsvHeader();
std::string microCsvRow(const ContactSnapshot& s, const MicroMeasures& m);

}  // namespace lsgrain
