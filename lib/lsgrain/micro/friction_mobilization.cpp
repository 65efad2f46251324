#include "lsgrain/micro/friction_mobilization.h"

namespace lsgrain {

FrictionMobilization frictionMobilization(const ContactSnapshot& s)
{
    FrictionMobilization m;
    double sumN = 0, sumT = 0, sumRatio = 0;
    int sliding = 0;
    for (const ContactSample& c : s.contacts) {
        const double fn = c.fn.norm();
        if (c.withWall() || !(fn > 0)) continue;
        const double ft = c.ft.norm();
        sumN += fn, sumT += ft, sumRatio += ft / fn, sliding += c.sliding, ++m.contacts;
    }
    if (m.contacts > 0) {
        m.ratioOfMeans = sumT / sumN, m.meanOfRatios = sumRatio / m.contacts;
        m.slidingFraction = double(sliding) / m.contacts, m.meanNormalForce = sumN / m.contacts;
    }
    return m;
}

}  // namespace lsgrain
