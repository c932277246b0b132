#pragma once
// Polled hops: a reader whose samples a thread pinned to one CPU spins for, instead of the
// delivery thread calling back (Reader::on_data), for a cell that gives that core to the hop.
//
//   --poll-reader vision/features@1        (repeatable; or $TWEEZERS_POLL_READERS="T@C,T@C")
//
// What it buys on Fast DDS 2.9.1: a sample still reaches the reader's history through the
// delivery thread (the data-sharing listener, or the transport's receive thread): take() does
// not read the writer's segment itself (DataSharingListener::process_new_data has no caller
// but the listener's own run()). The spinner keeps its core out of the halt state, so that
// wake-up lands on a running core, and the hop's work runs in the spinner at once. It costs
// the whole core at 100% whether samples come or not, hence the warning at start, and it is
// off unless asked for a topic.
#include <sched.h>

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace eprosima::fastdds::dds {
class DataReader;
}

namespace tweezers::runtime {

// topic -> CPU. Parsed from "TOPIC@CPU" items; where names the option or variable in errors.
// Throws std::invalid_argument naming the item: no '@', an empty topic, a CPU that is not
// a number or is not one this process may run on (its affinity mask), a topic or a CPU
// given twice.
std::map<std::string, int> parse_poll_readers(const std::vector<std::string>& items,
                                              const std::string& where);

// "0-1" style list of the CPUs this process may run on, for messages.
std::string allowed_cpus();

// The spinning thread of one polled reader: pinned to cpu, it calls fn whenever the reader
// has data (its StatusCondition's data_available trigger, which take() clears), pausing the
// CPU between looks. Under SCHED_FIFO/RR it runs one priority below the creating thread, so
// the node's delivery threads, which must put the samples into the reader, pre-empt it on
// its core. fn takes the samples (take, take_loaned); it runs in the spinner, never
// concurrently with itself. Destruction stops and joins the thread.
class PolledDelivery {
 public:
  PolledDelivery(eprosima::fastdds::dds::DataReader& reader, int cpu, std::function<void()> fn);
  ~PolledDelivery();
  PolledDelivery(const PolledDelivery&) = delete;
  PolledDelivery& operator=(const PolledDelivery&) = delete;

  // The thread's setup failures (affinity, priority), empty if none; set before any fn call.
  const std::string& setup_error() const noexcept { return setup_error_; }

 private:
  void run(eprosima::fastdds::dds::DataReader& reader, int cpu, int policy, sched_param param);
  std::atomic<bool> stop_{false};
  std::atomic<bool> ready_{false};
  std::string setup_error_;
  std::function<void()> fn_;
  std::thread thread_;
};

}  // namespace tweezers::runtime
