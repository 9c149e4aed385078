#pragma once
// Reading .lcmlog files (LCM log format: per event a 28-byte big-endian header with sync word
// 0xEDA1DA01, event number, receive timestamp in microseconds, channel and data lengths), per
// channel statistics and CSV export of any channel with every field flattened.

#include <cstdint>
#include <fstream>
#include <iosfwd>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "stride/lcmschema/schema.hpp"

namespace stride::logexport {

class LogError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct LogEvent {
    int64_t event_number = 0;
    int64_t timestamp_us = 0;  // receive time of the logger, microseconds since the epoch
    std::string channel;
    std::vector<uint8_t> data;  // the encoded message, starting with its 8-byte fingerprint
};

// Sequential reader. A damaged region is skipped up to the next sync word (counted in
// skippedBytes()); an event cut off at the end of the file (logger killed) ends the log and sets
// truncated().
class LogReader {
  public:
    explicit LogReader(const std::string& path);  // throws LogError if the file cannot be opened
    bool next(LogEvent& ev);
    bool truncated() const { return truncated_; }
    uint64_t skippedBytes() const { return skipped_; }
    const std::string& path() const { return path_; }

  private:
    bool readExact(void* dst, std::size_t n);
    std::string path_;
    std::ifstream in_;
    bool truncated_ = false;
    uint64_t skipped_ = 0;
};

// Appends events to a new log file in the same format (tests, tools that cut logs).
class LogWriter {
  public:
    explicit LogWriter(const std::string& path);  // truncates; throws LogError
    void write(int64_t timestamp_us, const std::string& channel, const void* data, std::size_t len);

  private:
    std::ofstream out_;
    int64_t next_event_ = 0;
};

struct ChannelStats {
    std::string channel;
    int64_t count = 0;
    int64_t bytes = 0;
    int64_t first_log_us = 0, last_log_us = 0;  // receive timestamps
    std::string type;  // "stride.imu_t", or "?0x..." for an unknown fingerprint
    bool mixed_types = false;
    int64_t utime_count = 0;  // messages whose type has `int64_t utime` first
    int64_t first_utime = 0, last_utime = 0;
    int64_t min_utime = 0, max_utime = 0;
    // Messages per second from the messages' own utime (span first..last), 0 if undefined.
    double rateFromUtime() const;
    // Messages per second from the log's receive timestamps.
    double rateFromLog() const;
};

struct LogStats {
    std::map<std::string, ChannelStats> channels;
    int64_t events = 0;
    int64_t first_log_us = 0, last_log_us = 0;
    bool truncated = false;
    uint64_t skipped_bytes = 0;
};

// Counts messages per channel with their time spans. `schema` (optional) names the types and
// gives each message's utime.
LogStats computeLogStats(const std::string& path, const lcmschema::Schema* schema = nullptr);

struct CsvResult {
    int64_t rows = 0;
    std::string type;
    int64_t other_type = 0;   // messages on the channel of another type (skipped)
    int64_t undecodable = 0;  // skipped
    std::vector<std::string> columns;
};

// Writes one channel as CSV: header row (log_utime, then every flattened field; for variable
// arrays the union of all elements seen, empty cells where a message has fewer), one row per
// message of the channel's type (the type of its first decodable message). Throws LogError if the
// channel has no decodable message.
CsvResult exportCsv(const std::string& log_path, const std::string& channel,
                    const lcmschema::Schema& schema, std::ostream& out);

// RFC 4180 quoting where needed.
std::string csvEscape(const std::string& s);

}  // namespace stride::logexport
