// Friction mobilization (paper section 5.3). Over the body-body contacts with a
// positive normal force: I_m = mean|f_t| / mean|f_n| (the paper's text) and mean(|f_t|/|f_n|)
// (its Fig. 15 caption), both <= mu_p; and the fraction of those contacts that slide.
#pragma once
#include "lsgrain/micro/contact_snapshot.h"

namespace lsgrain {

struct FrictionMobilization {
    int contacts = 0;            ///< body-body contacts with |f_n| > 0
    double ratioOfMeans = 0;     ///< mean|f_t| / mean|f_n|
    double meanOfRatios = 0;     ///< mean(|f_t| / |f_n|)
    double slidingFraction = 0;  ///< of those contacts
    double meanNormalForce = 0;  ///< N
};

FrictionMobilization frictionMobilization(const ContactSnapshot& s);

}  // namespace lsgrain
