// writeTextFile: write a whole text file atomically (temporary + rename); throws lsgrain::Error.
#pragma once
#include <string>

namespace lsgrain {

void writeTextFile(const std::string& path, const std::string& text);

}  // namespace lsgrain
