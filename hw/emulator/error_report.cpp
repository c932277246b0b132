#include "hw/emulator/error_report.hpp"

#include <cstdio>

namespace tweezers::hw::emulator {

std::uint64_t error_total(const ServerCounters& c) noexcept {
  std::uint64_t n = c.wrong_model + c.oversize + c.queue_full;
  for (std::size_t i = 1; i < c.rejected.size(); ++i) n += c.rejected[i];
  return n;
}

std::optional<std::string> ErrorReport::update(const ServerCounters& c, std::uint64_t now_ns) {
  const std::uint64_t total = error_total(c);
  if (total == last_total_) return std::nullopt;
  if (any_ && now_ns - last_ns_ < period_ns_) return std::nullopt;
  char head[128];
  std::snprintf(head, sizeof head,
                "bad datagrams: %llu (+%llu in %.1f s):", static_cast<unsigned long long>(total),
                static_cast<unsigned long long>(total - last_total_),
                any_ ? static_cast<double>(now_ns - last_ns_) / 1e9 : 0.0);
  std::string line = head;
  const auto part = [&line](std::string_view name, std::uint64_t n) {
    if (n == 0) return;
    line.append(" ").append(name).append(" ").append(std::to_string(n)).append(",");
  };
  for (std::size_t i = 1; i < c.rejected.size(); ++i) {
    part(protocol::to_string(static_cast<protocol::DecodeError>(i)), c.rejected[i]);
  }
  part("wrong_model", c.wrong_model);
  part("oversize", c.oversize);
  part("queue_full", c.queue_full);
  if (line.back() == ',') line.pop_back();
  last_total_ = total;
  last_ns_ = now_ns;
  any_ = true;
  return line;
}

}  // namespace tweezers::hw::emulator
