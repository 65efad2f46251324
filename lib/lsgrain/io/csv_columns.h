// readCsvColumns: a CSV file of numbers under one header row (a run's timeseries.csv, ...) as named
// columns, in the header's order. Every field must be a number and every row as long as the header.
#pragma once
#include <string>
#include <vector>

namespace lsgrain {

struct CsvColumns {
    std::string path;                          ///< the file read (for messages)
    std::vector<std::string> names;            ///< the header, in order
    std::vector<std::vector<double>> values;   ///< values[k]: column names[k], one entry per row

    /// The column `name`, or nullptr when the header lacks it.
    const std::vector<double>* find(const std::string& name) const;
    /// The column `name`; throws lsgrain::Error "PATH: lacks the column NAME" when the header lacks it.
    const std::vector<double>& at(const std::string& name) const;
};

/// Throws lsgrain::Error naming the file (and the row, counting the header as row 1): unreadable,
/// empty, a field that is not a number, a row with more or fewer fields than the header.
/// Empty lines are skipped.
CsvColumns readCsvColumns(const std::string& path);

}  // namespace lsgrain
