// stride_test_publisher: publishes messages of any schema type at a fixed rate for the tool tests.
//   stride_test_publisher CHANNEL TYPE RATE_HZ COUNT [SEED] [--linger S]
// Fields are random (seeded); `utime` is the wall clock and an int64 `seq` the message index, so
// receivers can check values and loss. Absolute deadlines keep the rate exact on average.
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <string>

#include "random_fields.hpp"
#include "stride/lcmschema/codec.hpp"

namespace ls = stride::lcmschema;

int main(int argc, char** argv) {
    if (argc < 5) {
        std::cerr << "usage: stride_test_publisher CHANNEL TYPE RATE_HZ COUNT [SEED] [LINGER_S]\n";
        return 2;
    }
    const std::string channel = argv[1];
    const ls::Schema schema = ls::Schema::loadDefault();
    const ls::StructType* type = schema.find(argv[2]);
    if (type == nullptr) {
        std::cerr << "stride_test_publisher: unknown type " << argv[2] << "\n";
        return 2;
    }
    const double rate = std::atof(argv[3]);
    const long count = std::atol(argv[4]);
    const auto seed = static_cast<uint32_t>(argc > 5 ? std::atol(argv[5]) : 1);
    const double linger_s = argc > 6 ? std::atof(argv[6]) : 0.0;
    lcm::LCM lc;
    if (!lc.good()) return 1;
    ls::test::RandomFields gen(schema, seed);
    timespec next{};
    clock_gettime(CLOCK_MONOTONIC, &next);
    const long period_ns = static_cast<long>(1e9 / rate);
    for (long i = 0; i < count; ++i) {
        auto fields = gen.make(*type);
        for (auto& f : fields) {
            if (f.name == "utime") {
                timespec rt{};
                clock_gettime(CLOCK_REALTIME, &rt);
                f.value = static_cast<int64_t>(rt.tv_sec) * 1000000 + rt.tv_nsec / 1000;
            } else if (f.name == "seq" && f.kind == ls::Kind::Int64) {
                f.value = static_cast<int64_t>(i);
            }
        }
        const auto bytes = ls::encode(schema, *type, fields);
        if (lc.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size())) != 0) {
            std::cerr << "stride_test_publisher: publish failed\n";
            return 1;
        }
        next.tv_nsec += period_ns;
        while (next.tv_nsec >= 1000000000L) {
            next.tv_nsec -= 1000000000L;
            ++next.tv_sec;
        }
        clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
    }
    std::printf("published %ld\n", count);
    std::fflush(stdout);
    if (linger_s > 0) {
        timespec l{static_cast<time_t>(linger_s),
                   static_cast<long>((linger_s - static_cast<long>(linger_s)) * 1e9)};
        nanosleep(&l, nullptr);
    }
    return 0;
}
