#include "lsgrain/io/check_vdb_file.h"

#include "lsgrain/error.h"

#include <openvdb/io/GridDescriptor.h>
#include <openvdb/openvdb.h>

#include <algorithm>
#include <array>
#include <bitset>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

// The layout mirrors OpenVDB 10.0.1's readers, step for step: io::Archive::readHeader,
// MetaMap::readMeta, io::GridDescriptor::read, io::Archive::readGrid, math::Transform::read,
// RootNode/InternalNode/LeafNode::readTopology and readBuffers, io::readCompressedValues and
// io::bloscFromStream/unzipFromStream. Every read is bounded by the file's size before it is made.

namespace lsgrain {
namespace {

constexpr std::int64_t kMagic = 0x56444220;
constexpr std::uint32_t kMinVersion = 222;  // OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION
constexpr std::uint32_t kZip = 0x1, kActiveMask = 0x2, kBlosc = 0x4;
constexpr std::int32_t kMaxCoord = 1 << 30;  // keeps OpenVDB's node arithmetic inside int32
const std::string kHalfSuffix = "_HalfFloat";

class Walker {
public:
    explicit Walker(const std::string& path) : path_(path), in_(path, std::ios::binary)
    {
        std::error_code ec;
        size_ = std::filesystem::file_size(path, ec);
        if (ec || !in_) throw Error(path + ": cannot read VDB file");
    }

    [[noreturn]] void fail(const std::string& what) const
    {
        const std::string in = grid_.empty() ? "" : "grid '" + grid_ + "': ";
        throw Error(path_ + ": corrupt or truncated VDB file: " + in + what + " (byte " + std::to_string(pos_) + ")");
    }
    std::uint64_t pos() const { return pos_; }
    void setGrid(const std::string& name) { grid_ = name; }
    std::uint64_t left() const { return size_ - pos_; }

    void need(std::uint64_t n, const std::string& what) const
    {
        if (n > left()) fail(what + " runs past the end of the file");
    }
    void bytes(char* out, std::uint64_t n, const std::string& what)
    {
        need(n, what);
        if (!in_.read(out, std::streamsize(n))) fail(what + ": read error");
        pos_ += n;
    }
    template <class T>
    T get(const std::string& what)
    {
        T v{};
        bytes(reinterpret_cast<char*>(&v), sizeof v, what);
        return v;
    }
    void skip(std::uint64_t n, const std::string& what)
    {
        need(n, what);
        seek(pos_ + n);
    }
    void seek(std::uint64_t at)
    {
        if (at > size_) fail("an offset past the end of the file");
        pos_ = at;
        in_.clear();
        in_.seekg(std::streamoff(at));
    }
    std::string string(const std::string& what)
    {
        const auto n = get<std::uint32_t>(what + "'s length");
        need(n, what);  // before allocating
        std::string s(n, '\0');
        bytes(s.data(), n, what);
        return s;
    }

private:
    std::string path_, grid_;
    std::ifstream in_;
    std::uint64_t size_ = 0, pos_ = 0;
};

// A compressed chunk of `bytes` uncompressed bytes (io::bloscFromStream, io::unzipFromStream).
void chunk(Walker& w, std::uint64_t bytes, std::uint32_t compression)
{
    if (!(compression & (kBlosc | kZip))) return w.skip(bytes, "uncompressed values");
    const auto n = w.get<std::int64_t>("a chunk size");
    if (n <= 0) {  // stored uncompressed: OpenVDB 10.0 reads -n bytes before comparing
        if (std::uint64_t(-n) != bytes)
            w.fail("an uncompressed chunk of " + std::to_string(-n) + " bytes where " + std::to_string(bytes) +
                   " are due");
        return w.skip(bytes, "a chunk");
    }
    w.need(std::uint64_t(n), "a compressed chunk");
    if (compression & kBlosc) {  // the blosc header: nbytes at 4, cbytes at 12
        if (n < 16) w.fail("a blosc chunk shorter than its header");
        std::array<std::uint32_t, 4> h{};
        w.bytes(reinterpret_cast<char*>(h.data()), 16, "a blosc header");
        if (h[1] != bytes || h[3] != std::uint64_t(n)) w.fail("a blosc chunk whose header disagrees with its sizes");
        return w.skip(std::uint64_t(n) - 16, "a blosc chunk");
    }
    w.skip(std::uint64_t(n), "a zip chunk");
}

// io::DelayedLoadMetadata::readValue: a leaf mask (int8 each) and compressed sizes (int64 each).
void delayedLoad(Walker& w, std::uint32_t numBytes)
{
    if (numBytes == 0) return;
    const std::uint64_t start = w.pos(), end = start + numBytes;
    const auto count = w.get<std::uint32_t>("the delayed-load count");
    if (count > w.left()) w.fail("a delayed-load count of " + std::to_string(count));
    auto section = [&](std::uint32_t bytes, std::uint64_t raw) {
        if (bytes == 0) return w.skip(raw, "the delayed-load data");
        if (bytes < 16) w.fail("a blosc buffer shorter than its header");
        std::array<std::uint32_t, 4> h{};
        w.bytes(reinterpret_cast<char*>(h.data()), 16, "a blosc header");
        // Buffers under 128 bytes are padded to 128 before compression (points/StreamCompression).
        const bool padded = h[1] == 128 && raw <= 128;
        if ((h[1] != raw && !padded) || h[3] != bytes) w.fail("delayed-load metadata whose blosc header disagrees with its sizes");
        w.skip(bytes - 16, "the delayed-load data");
    };
    section(w.get<std::uint32_t>("the delayed-load mask size"), count);
    const auto sizes = w.get<std::uint32_t>("the delayed-load sizes' size");
    if (sizes != std::numeric_limits<std::uint32_t>::max()) section(sizes, std::uint64_t(count) * 8);
    if (w.pos() > end) w.fail("delayed-load metadata longer than its declared " + std::to_string(numBytes) + " bytes");
    w.seek(end);
}

// MetaMap::readMeta: typed values are read at their own size, strings and unknown types at the
// declared size.
void metaMap(Walker& w)
{
    const auto count = w.get<std::uint32_t>("the metadata count");
    if (std::uint64_t(count) * 12 > w.left()) w.fail("a metadata count of " + std::to_string(count));
    for (std::uint32_t i = 0; i < count; ++i) {
        const std::string name = w.string("a metadata name");
        const std::string type = w.string("a metadata type");
        const auto numBytes = w.get<std::uint32_t>("a metadata size");
        w.need(numBytes, "metadata '" + name + "'");
        if (type == "__delayedload") {
            delayedLoad(w, numBytes);
            continue;
        }
        if (type != "string" && openvdb::Metadata::isRegisteredType(type)) {
            const auto expected = openvdb::Metadata::createMetadata(type)->size();
            if (numBytes != expected)
                w.fail("metadata '" + name + "' of type " + type + " holds " + std::to_string(numBytes) +
                       " bytes, not " + std::to_string(expected));
        }
        w.skip(numBytes, "metadata '" + name + "'");
    }
}

// math::Transform::read for the linear maps: their sizes in bytes (doubles).
void transform(Walker& w)
{
    static const std::map<std::string, std::uint64_t> sizes = {
        {"AffineMap", 128},         {"UnitaryMap", 128},         {"ScaleMap", 120},
        {"UniformScaleMap", 120},   {"TranslationMap", 24},      {"ScaleTranslateMap", 144},
        {"UniformScaleTranslateMap", 144}};
    const std::string type = w.string("the transform type");
    const auto it = sizes.find(type);
    if (it == sizes.end()) w.fail("transform '" + type + "' is not a linear map (level sets need one)");
    w.skip(it->second, "the transform");
}

struct Tree {
    bool half = false;
    std::uint32_t compression = 0;
    std::vector<std::uint32_t> leafActive;  // active voxels per leaf, in buffer order
};

template <std::size_t Bits>
std::bitset<Bits> nodeMask(Walker& w, const char* what)
{
    std::array<std::uint64_t, Bits / 64> words{};
    w.bytes(reinterpret_cast<char*>(words.data()), Bits / 8, what);
    std::bitset<Bits> m;
    for (std::size_t i = 0; i < Bits; ++i) m[i] = (words[i / 64] >> (i % 64)) & 1u;
    return m;
}

// io::readCompressedValues for `size` values whose value mask has `active` bits on.
void compressedValues(Walker& w, const Tree& t, std::uint64_t size, std::uint64_t active)
{
    const auto flag = w.get<std::int8_t>("a node's compression flag");
    if (flag < 0 || flag > 6) w.fail("a node compression flag of " + std::to_string(flag));
    if (flag == 2 || flag == 4) w.skip(4, "an inactive value");
    if (flag == 5) w.skip(8, "two inactive values");
    if (flag >= 3 && flag <= 5) w.skip(size / 8, "a selection mask");
    const std::uint64_t count = (t.compression & kActiveMask) && flag != 6 ? active : size;
    if (t.half && count == 0) return;  // io::HalfReader reads nothing, not even a chunk size
    chunk(w, count * (t.half ? 2 : 4), t.compression);
}

template <std::size_t Log2, std::size_t ChildLog2>
void internalNode(Walker& w, Tree& t)
{
    constexpr std::size_t kSize = std::size_t(1) << (3 * Log2);
    const auto children = nodeMask<kSize>(w, "a child mask");
    const auto values = nodeMask<kSize>(w, "a value mask");
    compressedValues(w, t, kSize, values.count());
    for (std::size_t i = 0; i < kSize; ++i) {
        if (!children[i]) continue;
        if constexpr (ChildLog2 == 3) {
            t.leafActive.push_back(std::uint32_t(nodeMask<512>(w, "a leaf's value mask").count()));
        } else {
            internalNode<ChildLog2, 3>(w, t);
        }
    }
}

using Key = std::array<std::int32_t, 3>;

Key origin(Walker& w, const char* what)
{
    Key c{};
    w.bytes(reinterpret_cast<char*>(c.data()), 12, what);
    for (std::int32_t v : c)
        if (v % 4096 != 0 || v < -kMaxCoord || v > kMaxCoord)
            w.fail(std::string(what) + " " + std::to_string(v) + " is not a root-node origin");
    return c;
}

// RootNode::readTopology (format >= 213): background, tiles, then children, each sorted by origin
// as OpenVDB writes them (buffers follow the same order).
void rootNode(Walker& w, Tree& t)
{
    w.skip(4, "the background value");
    const auto numTiles = w.get<std::uint32_t>("the tile count");
    const auto numChildren = w.get<std::uint32_t>("the child count");
    if (std::uint64_t(numTiles) * 17 + std::uint64_t(numChildren) * 12 > w.left())
        w.fail(std::to_string(numTiles) + " tiles and " + std::to_string(numChildren) + " children");
    std::vector<Key> tiles;
    for (std::uint32_t n = 0; n < numTiles; ++n) {
        tiles.push_back(origin(w, "a tile origin"));
        if (n > 0 && !(tiles[n - 1] < tiles[n])) w.fail("tiles out of order");
        w.skip(4, "a tile value");
        const auto active = w.get<std::uint8_t>("a tile's active flag");
        if (active > 1) w.fail("a tile active flag of " + std::to_string(active));
    }
    Key last{};
    for (std::uint32_t n = 0; n < numChildren; ++n) {
        const Key c = origin(w, "a child origin");
        if (n > 0 && !(last < c)) w.fail("root children out of order");
        if (std::binary_search(tiles.begin(), tiles.end(), c)) w.fail("a child where a tile is");
        last = c;
        internalNode<5, 4>(w, t);
    }
}

void floatGrid(Walker& w, const VdbGridEntry& e, bool instance, std::int64_t blockPos, std::int64_t endPos)
{
    Tree t;
    t.half = e.halfFloat;
    t.compression = w.get<std::uint32_t>("the grid compression");
    if (t.compression & ~(kZip | kActiveMask | kBlosc)) w.fail("grid compression flags " + std::to_string(t.compression));
    metaMap(w);
    transform(w);
    if (instance) {
        if (std::int64_t(w.pos()) != endPos) w.fail("an instance that does not end at its grid's end");
        return;
    }
    w.get<std::int32_t>("the buffer count");
    rootNode(w, t);
    if (std::int64_t(w.pos()) != blockPos) w.fail("topology ends before its data block");
    for (std::uint32_t active : t.leafActive) {
        w.skip(64, "a leaf's value mask");
        compressedValues(w, t, 512, active);
    }
    if (std::int64_t(w.pos()) != endPos) w.fail("data ends before the grid's end");
}

struct Descriptor {
    VdbGridEntry entry;
    std::string unique, parent;
    std::int64_t gridPos = 0, blockPos = 0, endPos = 0;
};

}  // namespace

std::vector<VdbGridEntry> checkVdbFile(const std::string& path)
{
    openvdb::initialize();
    Walker w(path);
    if (w.left() < 8 || w.get<std::int64_t>("the file header") != kMagic) throw Error(path + ": not a VDB file");
    const auto version = w.get<std::uint32_t>("the file version");
    if (version < kMinVersion || version > openvdb::OPENVDB_FILE_VERSION)
        w.fail("file format " + std::to_string(version) + " (lsgrain reads 222 to " +
               std::to_string(openvdb::OPENVDB_FILE_VERSION) + ": OpenVDB 3.0 or later)");
    w.skip(8, "the library version");
    if (w.get<std::uint8_t>("the grid-offsets flag") != 1) w.fail("a stream without grid offsets (save it as a file)");
    std::string uuid(36, '\0');
    w.bytes(uuid.data(), 36, "the file's UUID");
    for (std::size_t i = 0; i < uuid.size(); ++i) {
        const bool dash = i == 8 || i == 13 || i == 18 || i == 23;
        if (dash ? uuid[i] != '-' : !std::isxdigit(static_cast<unsigned char>(uuid[i]))) w.fail("a malformed UUID");
    }
    metaMap(w);
    const auto count = w.get<std::int32_t>("the grid count");
    if (count < 0 || std::uint64_t(count) * 36 > w.left()) w.fail("a grid count of " + std::to_string(count));
    std::vector<Descriptor> ds;
    for (std::int32_t i = 0; i < count; ++i) {
        Descriptor d;
        d.unique = w.string("a grid name");
        d.entry.name = openvdb::io::GridDescriptor::nameAsString(d.unique);
        d.entry.type = w.string("a grid type");
        const std::size_t n = d.entry.type.size(), k = kHalfSuffix.size();
        if (n > k && d.entry.type.compare(n - k, k, kHalfSuffix) == 0) d.entry.type.resize(n - k), d.entry.halfFloat = true;
        d.entry.isFloat = d.entry.type == openvdb::FloatGrid::gridType();
        d.parent = w.string("an instance parent's name");
        d.gridPos = w.get<std::int64_t>("a grid offset");
        d.blockPos = w.get<std::int64_t>("a data-block offset");
        d.endPos = w.get<std::int64_t>("a grid-end offset");
        // An instance (a grid sharing another's tree) stores no data block: its blockPos is 0.
        const std::int64_t block = d.parent.empty() ? d.blockPos : d.gridPos;
        if (d.gridPos < std::int64_t(w.pos()) || block < d.gridPos || d.endPos < block)
            w.fail("grid '" + d.entry.name + "' has offsets out of order");
        w.seek(std::uint64_t(d.endPos));
        ds.push_back(d);
    }
    for (const Descriptor& d : ds) {
        if (!d.entry.isFloat) continue;
        const bool instance = !d.parent.empty();
        if (instance) {
            auto p = std::find_if(ds.begin(), ds.end(), [&](const Descriptor& o) { return o.unique == d.parent; });
            if (p == ds.end() || !p->entry.isFloat || !p->parent.empty())
                w.fail("grid '" + d.entry.name + "' is an instance of a missing or non-float grid");
        }
        w.seek(std::uint64_t(d.gridPos));
        w.setGrid(d.entry.name);
        floatGrid(w, d.entry, instance, d.blockPos, d.endPos);
    }
    std::vector<VdbGridEntry> out;
    for (const Descriptor& d : ds) out.push_back(d.entry);
    return out;
}

}  // namespace lsgrain
