// Force chains for ParaView (paper Fig. 16): one segment per contact branch,
// body centroid -> contact point, cell data f_n (N) and f_n / mean f_n over the body-body
// contacts; wall contacts are left out. Written atomically as .vtp.
#pragma once
#include "lsgrain/micro/contact_snapshot.h"

#include <string>

namespace lsgrain {

void writeForceChains(const ContactSnapshot& s, const std::string& path);

}  // namespace lsgrain
