// Length units of input files. Everything inside lsgrain is SI (metres).
#pragma once
#include <string>

namespace lsgrain {

enum class LengthUnit { m, cm, mm };

/// Metres per unit (m: 1, cm: 0.01, mm: 0.001).
double metresPer(LengthUnit u);
/// "m", "cm" or "mm"; throws lsgrain::Error otherwise.
LengthUnit parseLengthUnit(const std::string& s);
const char* toString(LengthUnit u);

}  // namespace lsgrain
