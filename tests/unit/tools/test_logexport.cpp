// .lcmlog reading/writing, per channel statistics and CSV export (no network: logs are written
// with lcm::LogFile and with our writer).
#include <gtest/gtest.h>

#include <filesystem>
#include <lcm/lcm-cpp.hpp>
#include <sstream>
#include <stride/imu_t.hpp>
#include <stride/step_plan_t.hpp>

#include "random_fields.hpp"
#include "stride/lcmschema/codec.hpp"
#include "stride/logexport/lcmlog.hpp"
#include "subprocess.hpp"

namespace ls = stride::lcmschema;
namespace le = stride::logexport;
namespace tt = stride::tools_test;

namespace {

const ls::Schema& schema() {
    static const ls::Schema s = ls::Schema::loadDirectory(STRIDE_LCM_SCHEMA_DIR);
    return s;
}

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> row;
    std::string cell;
    bool quoted = false, any = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                cell += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                cell += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            row.push_back(cell);
            cell.clear();
        } else if (c == '\n') {
            row.push_back(cell);
            rows.push_back(row);
            row.clear();
            cell.clear();
        } else {
            cell += c;
        }
        any = true;
    }
    if (any && (!cell.empty() || !row.empty())) {
        row.push_back(cell);
        rows.push_back(row);
    }
    return rows;
}

stride::imu_t imu(int64_t i) {
    stride::imu_t m{};
    m.utime = 1000000 + i * 10000;  // 100 Hz in the messages' own time
    m.seq = i;
    m.gyro_rad_s[0] = 0.5 * static_cast<double>(i);
    m.gyro_rad_s[2] = -1e-9;
    m.accel_m_s2[2] = 9.81;
    m.temperature_c = 25.0 + 0.01 * static_cast<double>(i);
    return m;
}

template <typename T>
std::vector<uint8_t> bytes(const T& m) {
    std::vector<uint8_t> b(m.getEncodedSize());
    m.encode(b.data(), 0, static_cast<int>(b.size()));
    return b;
}

// Writes a log with lcm::LogFile (LCM's own writer): IMU at 100 Hz log time, STEP_PLAN with a
// variable number of swing samples, a message of an unknown type, and GARBAGE.
std::string writeLcmLog(const std::string& dir, int n) {
    const std::string path = dir + "/test.lcmlog";
    lcm::LogFile log(path, "w");
    EXPECT_TRUE(log.good());
    for (int i = 0; i < n; ++i) {
        lcm::LogEvent ev{};
        const auto b = bytes(imu(i));
        ev.eventnum = 0;
        ev.timestamp = 5000000 + i * 10000;
        ev.channel = "IMU";
        ev.datalen = static_cast<int32_t>(b.size());
        ev.data = const_cast<uint8_t*>(b.data());
        EXPECT_EQ(log.writeEvent(&ev), 0);
        if (i % 10 == 0) {
            stride::step_plan_t sp{};
            sp.utime = 1000000 + i * 10000;
            sp.step_index = i / 10;
            sp.num_swing_samples = (i / 10) % 3;  // 0, 1, 2 samples
            for (int k = 0; k < sp.num_swing_samples; ++k) {
                sp.swing_time_s.push_back(0.1 * (k + 1));
                sp.swing_pos_m.push_back({1.0 * k, 2.0 * k, 3.0 * k});
            }
            const auto b2 = bytes(sp);
            ev.channel = "STEP_PLAN";
            ev.datalen = static_cast<int32_t>(b2.size());
            ev.data = const_cast<uint8_t*>(b2.data());
            EXPECT_EQ(log.writeEvent(&ev), 0);
        }
    }
    std::vector<uint8_t> junk = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    lcm::LogEvent ev{};
    ev.timestamp = 9000000;
    ev.channel = "GARBAGE";
    ev.datalen = static_cast<int32_t>(junk.size());
    ev.data = junk.data();
    log.writeEvent(&ev);
    return path;
}

}  // namespace

TEST(LogExport, StatsOfALcmLogFile) {
    const tt::TempDir tmp("logexport_stats");
    const std::string& dir = tmp.str();
    const std::string path = writeLcmLog(dir, 200);
    const le::LogStats st = le::computeLogStats(path, &schema());
    EXPECT_EQ(st.events, 200 + 20 + 1);
    EXPECT_FALSE(st.truncated);
    const auto& c = st.channels.at("IMU");
    EXPECT_EQ(c.count, 200);
    EXPECT_EQ(c.type, "stride.imu_t");
    EXPECT_EQ(c.first_utime, 1000000);
    EXPECT_EQ(c.last_utime, 1000000 + 199 * 10000);
    EXPECT_NEAR(c.rateFromUtime(), 100.0, 1e-9);
    EXPECT_NEAR(c.rateFromLog(), 100.0, 1e-9);
    EXPECT_EQ(st.channels.at("STEP_PLAN").count, 20);
    EXPECT_EQ(st.channels.at("STEP_PLAN").type, "stride.step_plan_t");
    EXPECT_EQ(st.channels.at("GARBAGE").type.rfind("?0x0102030405060708", 0), 0u);
}

TEST(LogExport, CsvOfEveryField) {
    const tt::TempDir tmp("logexport_csv");
    const std::string& dir = tmp.str();
    const std::string path = writeLcmLog(dir, 50);
    std::ostringstream out;
    const le::CsvResult r = le::exportCsv(path, "IMU", schema(), out);
    EXPECT_EQ(r.rows, 50);
    EXPECT_EQ(r.type, "stride.imu_t");
    const auto rows = parseCsv(out.str());
    ASSERT_EQ(rows.size(), 51u);
    const std::vector<std::string> header = {
        "log_utime",     "utime",         "seq",           "gyro_rad_s[0]", "gyro_rad_s[1]",
        "gyro_rad_s[2]", "accel_m_s2[0]", "accel_m_s2[1]", "accel_m_s2[2]", "temperature_c"};
    EXPECT_EQ(rows[0], header);
    for (int i = 0; i < 50; ++i) {
        const auto& row = rows[static_cast<std::size_t>(i) + 1];
        ASSERT_EQ(row.size(), header.size());
        EXPECT_EQ(std::stoll(row[0]), 5000000 + i * 10000);
        EXPECT_EQ(std::stoll(row[2]), i);
        // Shortest round-trip text: reads back to the same double.
        EXPECT_EQ(std::stod(row[3]), 0.5 * i);
        EXPECT_EQ(std::stod(row[5]), -1e-9);
        EXPECT_EQ(std::stod(row[9]), 25.0 + 0.01 * i);
    }
}

TEST(LogExport, CsvOfVariableArraysHasTheUnionOfColumns) {
    const tt::TempDir tmp("logexport_var");
    const std::string& dir = tmp.str();
    const std::string path = writeLcmLog(dir, 50);
    std::ostringstream out;
    const le::CsvResult r = le::exportCsv(path, "STEP_PLAN", schema(), out);
    EXPECT_EQ(r.rows, 5);
    const auto rows = parseCsv(out.str());
    ASSERT_EQ(rows.size(), 6u);
    const auto& h = rows[0];
    auto col = [&](const std::string& n) {
        const auto it = std::find(h.begin(), h.end(), n);
        EXPECT_NE(it, h.end()) << n;
        return static_cast<std::size_t>(it - h.begin());
    };
    // Schema order is kept: swing_time_s[*] before swing_pos_m[*][*].
    EXPECT_LT(col("swing_time_s[1]"), col("swing_pos_m[0][0]"));
    EXPECT_LT(col("swing_time_s[0]"), col("swing_time_s[1]"));
    EXPECT_LT(col("swing_pos_m[0][2]"), col("swing_pos_m[1][0]"));
    EXPECT_EQ(h.back(), "swing_pos_m[1][2]");
    // Message 0 has no samples: empty cells; message 2 has two.
    EXPECT_EQ(rows[1][col("swing_time_s[0]")], "");
    EXPECT_EQ(rows[3][col("swing_pos_m[1][2]")], "3");
    EXPECT_EQ(rows[3][col("num_swing_samples")], "2");
    for (const auto& row : rows) EXPECT_EQ(row.size(), h.size());
}

TEST(LogExport, UnknownOrMissingChannelIsAnError) {
    const tt::TempDir tmp("logexport_err");
    const std::string& dir = tmp.str();
    const std::string path = writeLcmLog(dir, 5);
    std::ostringstream out;
    EXPECT_THROW(le::exportCsv(path, "NOPE", schema(), out), le::LogError);
    EXPECT_THROW(le::exportCsv(path, "GARBAGE", schema(), out), le::LogError);
    EXPECT_THROW(le::LogReader("/nonexistent.lcmlog"), le::LogError);
}

TEST(LogExport, OurWriterIsReadByLcmAndEveryTypeRoundTrips) {
    const tt::TempDir tmp("logexport_writer");
    const std::string& dir = tmp.str();
    const std::string path = dir + "/w.lcmlog";
    std::map<std::string, std::vector<std::vector<ls::Field>>> sent;
    {
        le::LogWriter w(path);
        ls::test::RandomFields gen(schema(), 42);
        int64_t t = 1000;
        for (int k = 0; k < 3; ++k) {
            for (const auto& type : schema().types()) {
                const auto fields = gen.make(type);
                const auto b = ls::encode(schema(), type, fields);
                w.write(t += 1000, "CH_" + type.name, b.data(), b.size());
                sent["CH_" + type.name].push_back(fields);
            }
        }
    }
    lcm::LogFile log(path, "r");
    ASSERT_TRUE(log.good());
    int n = 0;
    while (const lcm::LogEvent* ev = log.readNextEvent()) {
        EXPECT_EQ(ev->eventnum, n);
        ++n;
    }
    EXPECT_EQ(n, static_cast<int>(3 * schema().types().size()));
    for (const auto& [channel, msgs] : sent) {
        std::ostringstream out;
        const auto r = le::exportCsv(path, channel, schema(), out);
        EXPECT_EQ(r.rows, 3) << channel;
        const auto rows = parseCsv(out.str());
        ASSERT_EQ(rows.size(), 4u) << channel;
        for (std::size_t m = 0; m < 3; ++m) {
            // Every value of every message is in its column.
            for (const auto& f : msgs[m]) {
                const auto it = std::find(rows[0].begin(), rows[0].end(), f.name);
                ASSERT_NE(it, rows[0].end()) << channel << " " << f.name;
                EXPECT_EQ(rows[m + 1][static_cast<std::size_t>(it - rows[0].begin())],
                          ls::formatValue(f))
                    << channel << " " << f.name;
            }
        }
    }
}

TEST(LogExport, TruncatedAndDamagedLogs) {
    const tt::TempDir tmp("logexport_damage");
    const std::string& dir = tmp.str();
    const std::string path = writeLcmLog(dir, 30);
    std::string data = tt::readFile(path);
    // Damage: 7 junk bytes in the middle of the file, and the last event cut in half.
    std::string damaged =
        data.substr(0, 1000) + "JUNKJUN" + data.substr(1000, data.size() - 1000 - 5);
    const std::string bad = dir + "/bad.lcmlog";
    {
        std::ofstream f(bad, std::ios::binary);
        f << damaged;
    }
    const le::LogStats st = le::computeLogStats(bad, &schema());
    EXPECT_TRUE(st.truncated);
    EXPECT_GT(st.skipped_bytes, 0u);
    EXPECT_EQ(st.channels.count("GARBAGE"), 0u);  // the cut event
    // One IMU event was hit by the damage at byte 1000 at most.
    EXPECT_GE(st.channels.at("IMU").count, 29);
}

TEST(LogExport, CommandLine) {
    const tt::TempDir tmp("logexport_cli");
    const std::string& dir = tmp.str();
    const std::string path = writeLcmLog(dir, 40);
    const std::string exe = tt::bin("stride-logexport");
    auto r = tt::run(exe + " " + path + " --list");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("IMU"), std::string::npos);
    EXPECT_NE(r.out.find("stride.imu_t"), std::string::npos);
    r = tt::run(exe + " " + path + " --stats --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"channel\": \"IMU\", \"type\": \"stride.imu_t\", \"count\": 40"),
              std::string::npos)
        << r.out;
    r = tt::run(exe + " " + path + " --channel IMU --out " + dir + "/imu.csv");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(parseCsv(tt::readFile(dir + "/imu.csv")).size(), 41u);
    r = tt::run(exe + " " + path + " --all-channels " + dir + "/all");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir + "/all/STEP_PLAN.csv"));
    EXPECT_FALSE(std::filesystem::exists(dir + "/all/GARBAGE.csv"));
    r = tt::run(exe + " " + path + " --channel NOPE");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("no message on channel 'NOPE'"), std::string::npos) << r.err;
    r = tt::run(exe + " " + path);
    EXPECT_EQ(r.exit_code, 2);
    r = tt::run(exe + " /nonexistent.lcmlog --list");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("/nonexistent.lcmlog: cannot open"), std::string::npos) << r.err;
}
