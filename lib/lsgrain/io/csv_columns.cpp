#include "lsgrain/io/csv_columns.h"

#include "lsgrain/error.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace lsgrain {

const std::vector<double>* CsvColumns::find(const std::string& name) const
{
    for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == name) return &values[k];
    return nullptr;
}

const std::vector<double>& CsvColumns::at(const std::string& name) const
{
    if (const auto* c = find(name)) return *c;
    throw Error(path + ": lacks the column " + name);
}

CsvColumns readCsvColumns(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot read");
    std::string line;
    if (!std::getline(in, line) || line.empty()) throw Error(path + ": empty");
    CsvColumns t;
    t.path = path;
    std::stringstream hs(line);
    for (std::string n; std::getline(hs, n, ',');) t.names.push_back(n);
    t.values.resize(t.names.size());
    long row = 1;
    while (std::getline(in, line)) {
        ++row;
        if (line.empty()) continue;
        std::stringstream ls(line);
        std::size_t k = 0;
        for (std::string v; std::getline(ls, v, ','); ++k) {
            if (k >= t.names.size()) throw Error(path + ":" + std::to_string(row) + ": more fields than the header");
            char* end = nullptr;
            const double x = std::strtod(v.c_str(), &end);
            if (end == v.c_str()) throw Error(path + ":" + std::to_string(row) + ": '" + v + "' is not a number");
            t.values[k].push_back(x);
        }
        if (k != t.names.size()) throw Error(path + ":" + std::to_string(row) + ": fewer fields than the header");
    }
    return t;
}

}  // namespace lsgrain
