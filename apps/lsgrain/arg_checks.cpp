#include "arg_checks.h"

#include "lsgrain/error.h"

#include <algorithm>
#include <charconv>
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
        // Plain decimal numbers only: from_chars reads no hexadecimal ("0x5"), no leading space
        // or '+', no "inf"/"nan" spelled out as numbers.
        double v = 0.0;
        const auto [end_, ec] = std::from_chars(item.data(), item.data() + item.size(), v, std::chars_format::general);
        const bool whole = ec == std::errc() && end_ == item.data() + item.size();
        if (item.empty() || !whole || !std::isfinite(v))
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
