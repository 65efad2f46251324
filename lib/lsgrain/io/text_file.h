// writeTextFile: write a whole file atomically (temporary, checked, fsync, rename); throws
// lsgrain::Error naming the path (a full disk included) and leaves any previous file as it was.
#pragma once
#include <string>

namespace lsgrain {

void writeTextFile(const std::string& path, const std::string& text);

}  // namespace lsgrain
