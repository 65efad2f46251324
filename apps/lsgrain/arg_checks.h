// Checks of command-line values that CLI11 cannot express: strict number lists, outputs that
// would overwrite an input, output names whose extension disagrees with what is written.
// Each throws lsgrain::Error with one line naming the option or file.
#pragma once
#include <string>
#include <vector>

namespace lsgrain::cli {

/// "2.5,5,10" -> {2.5, 5, 10}; refuses empty items ("5,,10"), trailing junk ("5%"), non-finite values.
std::vector<double> parseNumberList(const std::string& option, const std::string& text);
/// {2.5, 5, 10} -> "2.5,5,10" (each as lsgrain::num writes it): what parseNumberList reads back.
std::string numberList(const std::vector<double>& values);

/// Refuses an output path that names one of the inputs (same file, through links or relative paths).
void refuseOverwrite(const std::string& output, const std::vector<std::string>& inputs);

/// Refuses `path` unless its extension (case-insensitive) is one of `extensions` (".ply", ...).
void requireExtension(const std::string& path, const std::vector<std::string>& extensions, const std::string& what);

}  // namespace lsgrain::cli
