#include "lsgrain/mesh/read_off.h"

#include "lsgrain/error.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lsgrain {
namespace {

/// Whitespace-separated words of a text, `#` comments skipped; knows how many bytes remain.
struct Words {
    const std::string& s;
    std::size_t at = 0;
    bool next(std::string& w)
    {
        while (at < s.size()) {
            if (s[at] == '#') {
                while (at < s.size() && s[at] != '\n') ++at;
            } else if (std::isspace(static_cast<unsigned char>(s[at]))) {
                ++at;
            } else {
                break;
            }
        }
        if (at >= s.size()) return false;
        const std::size_t b = at;
        while (at < s.size() && !std::isspace(static_cast<unsigned char>(s[at])) && s[at] != '#') ++at;
        w.assign(s, b, at - b);
        return true;
    }
    std::size_t left() const { return s.size() - at; }
};

bool isKeyword(const std::string& w)
{
    if (w.size() < 3 || w.compare(w.size() - 3, 3, "OFF") != 0) return false;
    for (std::size_t i = 0; i + 3 < w.size(); ++i)
        if (std::string("CNST4").find(w[i]) == std::string::npos) return false;
    return true;
}

}  // namespace

bool looksLikeOff(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".off") return true;
    std::ifstream f(path, std::ios::binary);
    std::string w;
    return bool(f >> w) && isKeyword(w);
}

Mesh readOff(const std::string& path, double scale)
{
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(path + ": cannot open file");
    std::stringstream buf;
    buf << f.rdbuf();
    const std::string text = buf.str();
    Words in{text};
    std::string w;
    auto fail = [&](const std::string& what) { return Error(path + ": " + what); };
    if (!in.next(w)) throw fail("file is empty");
    bool dim4 = false;
    if (isKeyword(w)) dim4 = w.find('4') != std::string::npos;
    else if (w.find_first_not_of("0123456789") == std::string::npos) in.at -= w.size();  // no keyword: counts first
    else throw fail("not an OFF file (no OFF keyword or counts)");
    auto integer = [&](const char* what) {
        if (!in.next(w)) throw fail(std::string("file ends before the ") + what);
        char* end = nullptr;
        const long long v = std::strtoll(w.c_str(), &end, 10);
        if (*end || v < 0) throw fail(std::string("bad ") + what + " '" + w + "'");
        return v;
    };
    auto number = [&](const std::string& where) {
        if (!in.next(w)) throw fail("file ends inside " + where);
        char* end = nullptr;
        const double v = std::strtod(w.c_str(), &end);
        if (*end) throw fail("bad number '" + w + "' in " + where);
        return v;
    };
    {
        Words peek = in;
        if (peek.next(w) && w == "BINARY") throw fail("binary OFF is not supported (convert it to ASCII OFF, STL or PLY)");
    }
    const long long nv = integer("vertex count"), nf = integer("face count");
    integer("edge count");
    // Each vertex takes at least 6 bytes ("0 0 0 "), each face 8 ("3 0 1 2 "): refuse what cannot fit.
    if (nv > (long long)(in.left() / 6) || nf > (long long)(in.left() / 8) || nv > 0x7fffffff)
        throw fail("counts " + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces do not fit in the file");
    Mesh m;
    m.vertices.reserve(std::size_t(nv));
    for (long long i = 0; i < nv; ++i) {
        const std::string where = "vertex " + std::to_string(i) + " of " + std::to_string(nv);
        double x[4] = {0, 0, 0, 1};
        for (int a = 0; a < (dim4 ? 4 : 3); ++a) x[a] = number(where);
        m.vertices.emplace_back(scale * x[0], scale * x[1], scale * x[2]);
        // Extra per-vertex values (normals, colours, texture) run to the end of the line.
        while (in.at < text.size() && text[in.at] != '\n') ++in.at;
    }
    for (long long i = 0; i < nf; ++i) {
        const std::string where = "face " + std::to_string(i) + " of " + std::to_string(nf);
        const long long n = integer(("vertex count of " + where).c_str());
        if (n > (long long)(in.left() / 2)) throw fail("file ends inside " + where);
        std::vector<int> poly;
        for (long long k = 0; k < n; ++k) {
            const double v = number(where);
            if (!(v >= 0 && v < double(nv) && v == std::floor(v)))
                throw fail(where + " refers to vertex " + w + ", file has " + std::to_string(nv));
            poly.push_back(int(v));
        }
        while (in.at < text.size() && text[in.at] != '\n') ++in.at;  // face colour
        for (std::size_t k = 2; k < poly.size(); ++k) m.triangles.push_back({poly[0], poly[k - 1], poly[k]});
    }
    return m;
}

}  // namespace lsgrain
