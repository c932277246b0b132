#pragma once
// Splits a child's output stream, which arrives in arbitrary chunks, into whole lines so
// each can be prefixed with the process name. A partial line waits for the rest; at end
// of stream it is flushed; a line longer than max_line is cut into pieces so a child
// that never writes '\n' cannot grow the buffer without bound.
#include <cstddef>
#include <string>
#include <string_view>

namespace tweezers::launch {

class LineBuffer {
 public:
  explicit LineBuffer(std::size_t max_line = 64 * 1024) : max_line_(max_line) {}

  // Calls on_line(std::string_view) for each complete line, without its '\n' (or "\r\n").
  template <class Fn>
  void feed(std::string_view bytes, Fn&& on_line) {
    while (!bytes.empty()) {
      const auto nl = bytes.find('\n');
      if (nl == std::string_view::npos) {
        partial_.append(bytes);
        bytes = {};
      } else {
        partial_.append(bytes.substr(0, nl));
        bytes.remove_prefix(nl + 1);
        emit(on_line);
      }
      while (partial_.size() >= max_line_) {
        const std::string piece = partial_.substr(0, max_line_);
        partial_.erase(0, max_line_);
        on_line(std::string_view(piece));
      }
    }
  }

  // End of stream: the last line, if it had no '\n'.
  template <class Fn>
  void flush(Fn&& on_line) {
    if (!partial_.empty()) emit(on_line);
  }

  std::size_t pending() const noexcept { return partial_.size(); }

 private:
  template <class Fn>
  void emit(Fn& on_line) {
    if (!partial_.empty() && partial_.back() == '\r') partial_.pop_back();
    on_line(std::string_view(partial_));
    partial_.clear();
  }
  std::size_t max_line_;
  std::string partial_;
};

}  // namespace tweezers::launch
