#include "lsgrain/mesh/read_ply.h"

#include "lsgrain/error.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace lsgrain {
namespace {

enum class Kind { Int, UInt, Float };
struct Type {
    int size = 0;
    Kind kind = Kind::Int;
};

bool parseType(const std::string& s, Type& t)
{
    static const char* names[][2] = {{"char", "int8"},  {"uchar", "uint8"},   {"short", "int16"},  {"ushort", "uint16"},
                                     {"int", "int32"},  {"uint", "uint32"},   {"float", "float32"}, {"double", "float64"}};
    for (int i = 0; i < 8; ++i)
        if (s == names[i][0] || s == names[i][1]) {
            t.size = i < 2 ? 1 : i < 4 ? 2 : i < 7 ? 4 : 8;
            t.kind = i >= 6 ? Kind::Float : i % 2 ? Kind::UInt : Kind::Int;
            return true;
        }
    return false;
}

struct Property {
    std::string name;
    Type type;  ///< of the value, or of each entry of a list
    bool list = false;
    Type countType;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> props;
};

enum class Format { Ascii, Little, Big };
enum class Got { Ok, End, Bad };

bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

/// Reads one value at a time from the data section; never past the end of the file.
class Cursor {
public:
    Cursor(const std::string& data, std::size_t pos, Format f) : d_(data), pos_(pos), f_(f) {}
    std::size_t left() const { return d_.size() - pos_; }
    void skip(std::size_t bytes) { pos_ += bytes; }  // binary; caller checked left()
    const std::string& token() const { return token_; }

    Got read(const Type& t, double& v)
    {
        if (f_ == Format::Ascii) return readAscii(v);
        if (left() < std::size_t(t.size)) return Got::End;
        const unsigned char* p = reinterpret_cast<const unsigned char*>(d_.data() + pos_);
        pos_ += t.size;
        std::uint64_t u = 0;  // assembled most significant byte first: host-independent
        for (int i = 0; i < t.size; ++i) u = (u << 8) | p[f_ == Format::Big ? i : t.size - 1 - i];
        if (t.kind == Kind::Float && t.size == 4) {
            const auto w = static_cast<std::uint32_t>(u);
            float x;
            std::memcpy(&x, &w, 4);
            v = x;
        } else if (t.kind == Kind::Float) {
            std::memcpy(&v, &u, 8);
        } else if (t.kind == Kind::Int && t.size < 8 && ((u >> (8 * t.size - 1)) & 1)) {
            v = double(std::int64_t(u | (~std::uint64_t(0) << (8 * t.size))));  // sign-extend
        } else {
            v = double(u);
        }
        return Got::Ok;
    }

private:
    Got readAscii(double& v)
    {
        while (pos_ < d_.size() && space(d_[pos_])) ++pos_;
        if (pos_ == d_.size()) return Got::End;
        std::size_t e = pos_;
        while (e < d_.size() && !space(d_[e])) ++e;
        const char* b = d_.data() + pos_;
        const char* end = d_.data() + e;
        token_.assign(b, std::min<std::size_t>(e - pos_, 32));
        pos_ = e;
        if (*b == '+' && end - b > 1) ++b;  // from_chars takes no '+'
        const auto r = std::from_chars(b, end, v);
        return r.ec == std::errc() && r.ptr == end ? Got::Ok : Got::Bad;
    }

    const std::string& d_;
    std::size_t pos_;
    Format f_;
    std::string token_;
};

struct PlyHeader {
    Format format = Format::Ascii;
    std::vector<Element> elems;
    std::size_t dataStart = 0;  ///< right after the end_header line's \n
};

/// The file's bytes; `fail` makes the error naming the file.
template <class Fail>
std::string readBytes(const std::string& path, const Fail& fail)
{
    std::string d;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw fail("cannot open file");
    d.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw fail("read error");
    return d;
}

/// One element or property line into `elems`; `bad` makes the error naming the line.
template <class Bad>
void parseDeclaration(const std::string& kw, std::istringstream& ls, std::vector<Element>& elems, const Bad& bad)
{
    if (kw == "element") {
        Element e;
        std::string n;
        ls >> e.name >> n;
        if (e.name.empty() || n.empty() || n.size() > 19 || n.find_first_not_of("0123456789") != std::string::npos)
            throw bad("bad element line (want 'element NAME COUNT')");
        e.count = std::stoull(n);
        elems.push_back(e);
        return;
    }
    if (elems.empty()) throw bad("property before any element");
    Property p;
    std::string t, ct;
    ls >> t;
    if (t == "list") {
        p.list = true;
        ls >> ct >> t;
        if (!parseType(ct, p.countType) || p.countType.kind == Kind::Float)
            throw bad("bad list count type '" + ct.substr(0, 32) + "'");
    }
    if (!parseType(t, p.type)) throw bad("unknown property type '" + t.substr(0, 32) + "'");
    if (!(ls >> p.name)) throw bad("property has no name");
    elems.back().props.push_back(p);
}

/// The header: lines end in \n or \r\n.
template <class Fail>
PlyHeader parseHeader(const std::string& d, const Fail& fail)
{
    PlyHeader h;
    std::size_t pos = 0;
    int lineNo = 0;
    bool haveFormat = false, ended = false;
    while (!ended) {
        if (pos >= d.size()) throw fail(lineNo ? "PLY header has no end_header line" : "file is empty");
        const std::size_t nl = d.find('\n', pos);
        const std::string line = d.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
        pos = nl == std::string::npos ? d.size() : nl + 1;
        ++lineNo;
        std::istringstream ls(line);
        std::string kw;
        ls >> kw;
        auto bad = [&](const std::string& why) { return fail("PLY header line " + std::to_string(lineNo) + ": " + why); };
        if (lineNo == 1) {
            std::string rest;
            if (kw != "ply" || ls >> rest) throw fail("not a PLY file (first line is not 'ply')");
        } else if (kw.empty() || kw == "comment" || kw == "obj_info") {
            continue;
        } else if (kw == "end_header") {
            ended = true;
        } else if (kw == "format") {
            std::string f;
            ls >> f;
            if (f == "ascii") h.format = Format::Ascii;
            else if (f == "binary_little_endian") h.format = Format::Little;
            else if (f == "binary_big_endian") h.format = Format::Big;
            else throw bad("unknown format '" + f.substr(0, 32) + "'");
            haveFormat = true;
        } else if (kw == "element" || kw == "property") {
            parseDeclaration(kw, ls, h.elems, bad);
        } else {
            throw bad("unknown keyword '" + kw.substr(0, 32) + "'");
        }
    }
    if (!haveFormat) throw fail("PLY header has no format line");
    h.dataStart = pos;
    return h;
}

/// Which element and properties hold the geometry.
struct PlyGeometry {
    int vertex = -1, face = -1, indices = -1;  ///< element, element, property of the face element
    int xyz[3] = {-1, -1, -1};                 ///< properties of the vertex element
    std::uint64_t vertices = 0;
};

template <class Fail>
PlyGeometry findGeometry(const std::vector<Element>& elems, const Fail& fail)
{
    PlyGeometry g;
    for (int k = 0; k < int(elems.size()); ++k) {
        const Element& e = elems[k];
        if (e.name != "vertex" && e.name != "face") continue;
        if ((e.name == "vertex" ? g.vertex : g.face) >= 0) throw fail("PLY header has two '" + e.name + "' elements");
        (e.name == "vertex" ? g.vertex : g.face) = k;
        for (int j = 0; j < int(e.props.size()); ++j) {
            const Property& p = e.props[j];
            for (int a = 0; a < 3 && e.name == "vertex"; ++a)
                if (p.name == std::string(1, char('x' + a))) {
                    if (p.list) throw fail("vertex property " + p.name + " is a list");
                    g.xyz[a] = j;
                }
            if (e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) g.indices = j;
        }
    }
    if (g.vertex < 0) throw fail("PLY file has no vertex element");
    if (g.xyz[0] < 0 || g.xyz[1] < 0 || g.xyz[2] < 0) throw fail("PLY vertex element lacks x, y or z");
    if (g.face >= 0 && g.indices < 0) throw fail("PLY face element has no vertex_indices list");
    g.vertices = elems[g.vertex].count;
    if (g.vertices > std::uint64_t(INT_MAX)) throw fail("PLY file declares " + std::to_string(g.vertices) + " vertices, too many");
    return g;
}

/// Reads element k's items: vertices (scaled) and fan-triangulated faces into m, the rest skipped.
template <class Fail>
void readElement(Cursor& cur, bool ascii, const std::vector<Element>& elems, int k, const PlyGeometry& g, double scale, Mesh& m,
                 const Fail& fail)
{
    const Element& e = elems[k];
    if (e.props.empty()) return;
    const std::string of = " of " + std::to_string(e.count);
    // Smallest possible item (ascii: one character and a separator per value): refuse a count
    // the rest of the file cannot hold before reserving anything.
    std::uint64_t minBytes = 0;
    bool fixed = !ascii;
    for (const Property& p : e.props) {
        minBytes += ascii ? 2 : p.list ? p.countType.size : p.type.size;
        fixed = fixed && !p.list;
    }
    const std::uint64_t fit = ascii ? (cur.left() + 1) / minBytes : cur.left() / minBytes;
    if (e.count > fit) {
        if (fixed) throw fail("file ends inside " + e.name + " " + std::to_string(fit) + of);
        throw fail("file too short for " + e.name + " count " + std::to_string(e.count) + " (" +
                   std::to_string(cur.left()) + " bytes left)");
    }
    if (k == g.vertex) m.vertices.reserve(e.count);
    if (k == g.face) m.triangles.reserve(e.count);
    if (fixed && k != g.vertex) {  // nothing we need: jump over it
        cur.skip(e.count * minBytes);
        return;
    }
    std::uint64_t i = 0;
    auto get = [&](const Type& t, double& v) {
        const Got got = cur.read(t, v);
        if (got == Got::End) throw fail("file ends inside " + e.name + " " + std::to_string(i) + of);
        if (got == Got::Bad)
            throw fail("bad number '" + cur.token() + "' in " + e.name + " " + std::to_string(i) + of);
    };
    std::vector<double> poly;
    for (; i < e.count; ++i) {
        Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
        for (int j = 0; j < int(e.props.size()); ++j) {
            const Property& p = e.props[j];
            double v = 0;
            if (!p.list) {
                get(p.type, v);
                for (int a = 0; a < 3; ++a)
                    if (k == g.vertex && j == g.xyz[a]) xyz[a] = v;
                continue;
            }
            get(p.countType, v);
            if (!(v >= 0 && v == std::floor(v)))
                throw fail("bad list length " + num(v) + " in " + e.name + " " + std::to_string(i) + of);
            // Range check in double first: casting a value beyond 2^64 to an integer is UB.
            if (v > double((cur.left() + 1) / (ascii ? 2 : p.type.size)))
                throw fail("file ends inside " + e.name + " " + std::to_string(i) + of);
            const auto n = static_cast<std::uint64_t>(v);
            const bool indices = k == g.face && j == g.indices;
            poly.clear();
            for (std::uint64_t c = 0; c < n; ++c) {
                get(p.type, v);
                if (indices) poly.push_back(v);
            }
            if (!indices) continue;
            for (double q : poly)
                if (!(q >= 0 && q < double(g.vertices) && q == std::floor(q)))
                    throw fail("face " + std::to_string(i) + of + " refers to vertex " + num(q) + ", file has " +
                               std::to_string(g.vertices) + " vertices");
            for (std::size_t t = 1; t + 1 < poly.size(); ++t)  // fan; fewer than 3 carry no surface
                m.triangles.push_back({int(poly[0]), int(poly[t]), int(poly[t + 1])});
        }
        if (k == g.vertex) m.vertices.push_back(scale * xyz);
    }
}

}  // namespace

Mesh readPly(const std::string& path, double scale)
{
    auto fail = [&](const std::string& what) { return Error(path + ": " + what); };
    const std::string d = readBytes(path, fail);
    const PlyHeader h = parseHeader(d, fail);
    const PlyGeometry g = findGeometry(h.elems, fail);
    Cursor cur(d, h.dataStart, h.format);
    Mesh m;
    for (int k = 0; k < int(h.elems.size()); ++k) readElement(cur, h.format == Format::Ascii, h.elems, k, g, scale, m, fail);
    return m;
}

}  // namespace lsgrain
