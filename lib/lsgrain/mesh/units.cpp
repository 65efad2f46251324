#include "lsgrain/mesh/units.h"

#include "lsgrain/error.h"

namespace lsgrain {

double metresPer(LengthUnit u)
{
    switch (u) {
    case LengthUnit::cm: return 0.01;
    case LengthUnit::mm: return 0.001;
    default: return 1.0;
    }
}

LengthUnit parseLengthUnit(const std::string& s)
{
    if (s == "m") return LengthUnit::m;
    if (s == "cm") return LengthUnit::cm;
    if (s == "mm") return LengthUnit::mm;
    throw Error("unknown length unit '" + s + "' (use m, cm or mm)");
}

const char* toString(LengthUnit u)
{
    switch (u) {
    case LengthUnit::cm: return "cm";
    case LengthUnit::mm: return "mm";
    default: return "m";
    }
}

}  // namespace lsgrain
