#pragma once
// The fast runner's lcm-logger (hosted_group.cpp), in process.

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace stride::fast {

// The group's lcm-logger in process: every message of `channels`, in handling order, with its
// publish time as the event's time stamp, through LCM's event-log writer.
class EventLog {
  public:
    EventLog(lcm::LCM& lcm, const std::string& path, const std::string& channels)
        : lcm_(lcm), file_(path, "w") {
        if (!file_.good()) throw std::runtime_error("cannot write the log " + path);
        sub_ = lcm_.subscribeFunction(channels, &EventLog::onMessage, this);
        sub_->setQueueCapacity(0);
    }
    ~EventLog() { lcm_.unsubscribe(sub_); }
    EventLog(const EventLog&) = delete;
    EventLog& operator=(const EventLog&) = delete;
    int64_t events() const { return events_; }
    int64_t failed() const { return failed_; }

  private:
    static void onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel,
                          EventLog* self) {
        lcm::LogEvent e{};
        e.eventnum = self->events_;
        e.timestamp = rbuf->recv_utime;
        e.channel = channel;
        e.datalen = static_cast<int32_t>(rbuf->data_size);
        e.data = rbuf->data;
        if (self->file_.writeEvent(&e) == 0) {
            ++self->events_;
        } else {
            ++self->failed_;
        }
    }
    lcm::LCM& lcm_;
    lcm::LogFile file_;
    lcm::Subscription* sub_ = nullptr;
    int64_t events_ = 0;
    int64_t failed_ = 0;
};

}  // namespace stride::fast
