#pragma once
// Waiting on several readers at once: a node that blocks on one reader's WaitSet hears
// another (system/trial, say) only when that wait ends, which in lockstep is a whole
// timeout per trial. AnyReader attaches the readers' status conditions (data available,
// as each Reader enables them) to one WaitSet. The readers must outlive it.
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>

#include <chrono>
#include <cstdint>
#include <vector>

namespace tweezers::runtime {

class AnyReader {
 public:
  // Each argument is a runtime::Reader (anything with native() -> DataReader*).
  template <class... Readers>
  explicit AnyReader(Readers&... readers) {
    (add(readers.native()), ...);
  }
  AnyReader(const AnyReader&) = delete;
  AnyReader& operator=(const AnyReader&) = delete;
  ~AnyReader() {
    for (auto* r : readers_) waitset_.detach_condition(r->get_statuscondition());
  }

  // Blocks until one of the readers has an unread sample or the timeout passes; true if
  // one has.
  bool wait(std::chrono::nanoseconds timeout) {
    if (any_unread()) return true;
    eprosima::fastdds::dds::ConditionSeq active;
    const auto secs = std::chrono::duration_cast<std::chrono::seconds>(timeout);
    const eprosima::fastrtps::Duration_t d(static_cast<int32_t>(secs.count()),
                                           static_cast<uint32_t>((timeout - secs).count()));
    waitset_.wait(active, d);
    return any_unread();
  }

 private:
  void add(eprosima::fastdds::dds::DataReader* r) {
    readers_.push_back(r);
    waitset_.attach_condition(r->get_statuscondition());
  }
  bool any_unread() const {
    for (auto* r : readers_) {
      if (r->get_unread_count() > 0) return true;
    }
    return false;
  }
  std::vector<eprosima::fastdds::dds::DataReader*> readers_;
  eprosima::fastdds::dds::WaitSet waitset_;
};

}  // namespace tweezers::runtime
