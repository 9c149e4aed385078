#include "stride/tune/csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>

namespace stride::tune {

namespace {

// Splits one CSV record (RFC 4180 quoting, no embedded newlines).
std::vector<std::string> splitRecord(const std::string& line) {
    std::vector<std::string> cells;
    std::string cur;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"') {
                if (i + 1 < line.size() && line[i + 1] == '"') {
                    cur += '"';
                    ++i;
                } else {
                    quoted = false;
                }
            } else {
                cur += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            cells.push_back(cur);
            cur.clear();
        } else if (c != '\r') {
            cur += c;
        }
    }
    cells.push_back(cur);
    return cells;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
}

}  // namespace

bool CsvTable::has(const std::string& name) const {
    for (const auto& c : columns)
        if (c == name) return true;
    return false;
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name) return data[i];
    std::string avail;
    for (const auto& c : columns) avail += (avail.empty() ? "" : ", ") + c;
    throw CsvError("no column '" + name + "' in the CSV; available: " + avail);
}

CsvTable readCsv(std::istream& in, const std::string& source,
                 const std::vector<std::string>& only) {
    CsvTable t;
    std::string line;
    std::size_t lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        if (!trim(line).empty()) break;
    }
    if (trim(line).empty()) throw CsvError(source + ": empty file, expected a header row");
    for (const auto& c : splitRecord(line)) t.columns.push_back(trim(c));
    const std::size_t header_cells = t.columns.size();
    std::vector<std::size_t> keep;  // cell index of each kept column
    if (only.empty()) {
        for (std::size_t i = 0; i < header_cells; ++i) keep.push_back(i);
    } else {
        for (const auto& name : only) {
            std::size_t i = 0;
            while (i < header_cells && t.columns[i] != name) ++i;
            if (i == header_cells) t.column(name);  // throws, listing the available columns
            keep.push_back(i);
        }
        t.columns = only;
    }
    t.data.resize(keep.size());
    while (std::getline(in, line)) {
        ++lineno;
        if (trim(line).empty()) continue;
        const auto cells = splitRecord(line);
        if (cells.size() != header_cells) {
            throw CsvError(source + ":" + std::to_string(lineno) + ": " +
                           std::to_string(cells.size()) + " cells, the header has " +
                           std::to_string(header_cells));
        }
        for (std::size_t i = 0; i < keep.size(); ++i) {
            const std::string s = trim(cells[keep[i]]);
            double v = std::numeric_limits<double>::quiet_NaN();
            if (!s.empty()) {
                char* end = nullptr;
                errno = 0;
                v = std::strtod(s.c_str(), &end);
                if (end == s.c_str() || *end != '\0') {
                    throw CsvError(source + ":" + std::to_string(lineno) + ": column '" +
                                   t.columns[i] + "': '" + s + "' is not a number");
                }
            }
            t.data[i].push_back(v);
        }
    }
    return t;
}

CsvTable readCsvFile(const std::string& path, const std::vector<std::string>& only) {
    std::ifstream f(path);
    if (!f) throw CsvError(path + ": cannot open for reading");
    return readCsv(f, path, only);
}

}  // namespace stride::tune
