#include "lsgrain/error.h"

#include <sstream>

namespace lsgrain {

std::string num(double x)
{
    std::ostringstream s;
    s << x;
    return s.str();
}

}  // namespace lsgrain
