#include "arg_checks.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;

namespace lsgrain::cli {

std::vector<double> parseNumberList(const std::string& option, const std::string& text)
{
    std::vector<double> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = std::min(text.find(',', start), text.size());
        const std::string item = text.substr(start, end - start);
        std::size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (item.empty() || used != item.size() || !std::isfinite(v))
            throw Error(option + " '" + text + "': '" + item + "' is not a number (give a comma-separated list such as 2.5,5,10)");
        out.push_back(v);
        if (end == text.size()) break;
        start = end + 1;
    }
    return out;
}

std::string numberList(const std::vector<double>& values)
{
    std::string text;
    for (double v : values) text += (text.empty() ? "" : ",") + num(v);
    return text;
}

void refuseOverwrite(const std::string& output, const std::vector<std::string>& inputs)
{
    std::error_code ec;
    for (const auto& in : inputs) {
        const bool same = fs::exists(output, ec) ? fs::equivalent(output, in, ec)
                                                 : fs::weakly_canonical(output, ec) == fs::weakly_canonical(in, ec);
        if (same) throw Error(output + ": is an input file; choose another output name");
    }
}

void requireExtension(const std::string& path, const std::vector<std::string>& extensions, const std::string& what)
{
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) return;
    std::string list;
    for (const auto& e : extensions) list += (list.empty() ? "" : ", ") + e;
    throw Error(path + ": " + what + " (name it " + list + ")");
}

}  // namespace lsgrain::cli
