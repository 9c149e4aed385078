// Numeric CSV tables with a header row, as written by stride-logexport (first column log_utime,
// then the flattened message fields; quoted cells allowed, empty cells read as NaN).
#pragma once

#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace stride::tune {

struct CsvError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct CsvTable {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> data;  ///< data[column][row]

    std::size_t rows() const { return data.empty() ? 0 : data.front().size(); }
    /// Column by exact name; throws CsvError listing the available columns if absent.
    const std::vector<double>& column(const std::string& name) const;
    bool has(const std::string& name) const;
};

/// Parses a CSV stream; `source` names it in errors ("file:line: ..."). Non-numeric cells and
/// rows with the wrong number of cells are errors; empty cells are NaN. With `only` given, just
/// those columns are read (a log's string fields elsewhere in the row do not matter); a column
/// of `only` missing from the header is an error listing the available ones.
CsvTable readCsv(std::istream& in, const std::string& source,
                 const std::vector<std::string>& only = {});
CsvTable readCsvFile(const std::string& path, const std::vector<std::string>& only = {});

}  // namespace stride::tune
