#pragma once
// Where an MCAP file's bytes go: through the page cache, or with O_DIRECT from aligned
// staging buffers straight to the device.
//
// Through the page cache every byte is copied by the kernel and later written back by
// its flusher threads; at a full frame stream (655 MB/s at 500 fps) that copy and the
// writeback cost the machine more CPU than the rest of the recorder, on the cores the
// pipeline runs on. With O_DIRECT the device reads the staging buffer itself: the
// recorder copies each byte once into it, and the kernel copies none. A thread of its
// own issues the writes, in order, so the device works while the next buffer fills
// instead of waiting for each write to finish.
//
// O_DIRECT needs the offset, the length and the buffer aligned. The staging buffers are;
// settle() sends what is staged with an unaligned tail as a zero-padded block, cuts the
// file back to its length, and keeps the tail to be written again in full. A recorder
// killed mid-run leaves what was written so far, possibly ending inside a chunk, which a
// reader reads up to its last complete chunk; what it loses is what was staged or in
// flight, at most kBuffers x kStageBytes. A file system that refuses O_DIRECT gets
// buffered writes; mode() says which ran.
//
// Not thread-safe: one thread writes.
#include <sys/uio.h>

#include <array>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace tweezers::record {

enum class FileIo { kBuffered, kDirect };
const char* file_io_name(FileIo io) noexcept;  // "buffered", "direct"

class FileOut {
 public:
  // Creates (truncates) path. Throws McapError naming the path and the system's reason.
  FileOut(const std::string& path, FileIo requested);
  ~FileOut();
  FileOut(const FileOut&) = delete;
  FileOut& operator=(const FileOut&) = delete;

  // Throw McapError on a write failure.
  void write(const void* data, std::size_t n);
  void writev(const iovec* iov, std::size_t count);
  // Hands everything written so far to the device (buffered: the kernel has it already).
  void settle();
  // settle(), then close. Throws McapError.
  void close();

  FileIo mode() const noexcept { return mode_; }
  // Why O_DIRECT was not used when it was asked for ("" otherwise).
  const std::string& fallback_reason() const noexcept { return fallback_; }
  std::uint64_t size() const noexcept { return size_; }

  // O_DIRECT's alignment: 4096 covers every logical block size Linux devices use.
  static constexpr std::size_t kAlign = 4096;
  static constexpr std::size_t kStageBytes = 8u << 20;
  static constexpr std::size_t kBuffers = 4;

 private:
  struct FreeAligned {
    void operator()(std::uint8_t* p) const noexcept;
  };
  struct Request {
    const std::uint8_t* data;
    std::size_t n;
    std::uint64_t offset;
    std::uint64_t truncate_to;  // 0: leave the length
  };
  void open_direct();
  void stage(const std::uint8_t* p, std::size_t n);
  // Direct: sends buffer cur_'s first n bytes, then moves on to a free buffer.
  void submit(std::size_t n, std::uint64_t truncate_to);
  void io_loop();
  void drain();  // waits for every request sent; throws the I/O thread's error
  void write_at(const std::uint8_t* p, std::size_t n, std::uint64_t offset);
  void write_all(const std::uint8_t* p, std::size_t n);
  [[noreturn]] void fail(const char* what) const;

  std::string path_;
  int fd_ = -1;
  FileIo mode_ = FileIo::kBuffered;
  std::string fallback_;
  std::uint64_t size_ = 0;  // bytes written (the file's length once settled)
  // Direct: buffer cur_'s [0, staged_) belongs at file offset stage_offset_ (aligned).
  std::array<std::unique_ptr<std::uint8_t, FreeAligned>, kBuffers> buffers_;
  std::size_t cur_ = 0;
  std::size_t staged_ = 0;
  std::uint64_t stage_offset_ = 0;
  // Between this thread and the I/O thread, under io_mutex_.
  std::mutex io_mutex_;
  std::condition_variable io_cv_;
  std::deque<Request> requests_;
  std::uint64_t sent_ = 0, done_ = 0;
  std::string io_error_;
  bool stopping_ = false;
  std::thread io_thread_;
};

}  // namespace tweezers::record
