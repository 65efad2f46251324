// liggghtsEngineOptions: what a triaxial config sets on the LIGGGHTS engine (liggghts_engine.h).
#include "lsgrain/liggghts/liggghts_engine.h"

namespace lsgrain {

LiggghtsEngineOptions liggghtsEngineOptions(const TriaxialConfig& c)
{
    LiggghtsEngineOptions o;
    o.law = c.law, o.density = c.density * c.densityScaling, o.damping.local = c.localDamping, o.nodes = c.nodes;
    return o;
}

}  // namespace lsgrain
