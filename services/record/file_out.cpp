#include "services/record/file_out.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "services/record/mcap_bytes.hpp"

namespace tweezers::record {

const char* file_io_name(FileIo io) noexcept {
  return io == FileIo::kDirect ? "direct" : "buffered";
}

void FileOut::FreeAligned::operator()(std::uint8_t* p) const noexcept {
  std::free(p);
}

FileOut::FileOut(const std::string& path, FileIo requested) : path_(path) {
  constexpr int kFlags = O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC;
  if (requested == FileIo::kDirect) {
    fd_ = ::open(path.c_str(), kFlags | O_DIRECT, 0644);
    if (fd_ >= 0) {
      open_direct();
      return;
    }
    if (errno != EINVAL) fail("cannot create");
    fallback_ = "the file system refuses O_DIRECT";
  }
  fd_ = ::open(path.c_str(), kFlags, 0644);
  if (fd_ < 0) fail("cannot create");
}

void FileOut::open_direct() {
  for (auto& b : buffers_) {
    void* p = std::aligned_alloc(kAlign, kStageBytes);
    if (p == nullptr) {
      ::close(fd_);
      fd_ = -1;
      throw McapError("cannot allocate " + std::to_string(kBuffers * (kStageBytes >> 20)) +
                      " MiB to stage " + path_ + " for O_DIRECT");
    }
    b.reset(static_cast<std::uint8_t*>(p));
  }
  mode_ = FileIo::kDirect;
  io_thread_ = std::thread([this] { io_loop(); });
}

FileOut::~FileOut() {
  try {
    close();
  } catch (const McapError&) {
    // The file stays as far as it got.
  }
  if (io_thread_.joinable()) {
    {
      std::lock_guard lock(io_mutex_);
      stopping_ = true;
    }
    io_cv_.notify_all();
    io_thread_.join();
  }
  if (fd_ >= 0) ::close(fd_);
}

void FileOut::fail(const char* what) const {
  throw McapError(std::string(what) + " " + path_ + ": " + std::strerror(errno));
}

void FileOut::write_all(const std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const ssize_t r = ::write(fd_, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) fail("cannot write");
    p += r;
    n -= static_cast<std::size_t>(r);
  }
}

void FileOut::write_at(const std::uint8_t* p, std::size_t n, std::uint64_t offset) {
  while (n > 0) {
    const ssize_t r = ::pwrite(fd_, p, n, static_cast<off_t>(offset));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) fail("cannot write");
    p += r;
    n -= static_cast<std::size_t>(r);
    offset += static_cast<std::uint64_t>(r);
  }
}

// The I/O thread: the requests in the order sent; the first failure stops it, and the
// writing thread throws it at its next submit, settle or close.
void FileOut::io_loop() {
  std::unique_lock lock(io_mutex_);
  while (true) {
    io_cv_.wait(lock, [&] { return stopping_ || !requests_.empty(); });
    if (requests_.empty()) return;
    const Request r = requests_.front();
    lock.unlock();
    std::string error;
    try {
      write_at(r.data, r.n, r.offset);
      if (r.truncate_to != 0 && ::ftruncate(fd_, static_cast<off_t>(r.truncate_to)) != 0) {
        fail("cannot set the length of");
      }
    } catch (const McapError& e) {
      error = e.what();
    }
    lock.lock();
    requests_.pop_front();
    ++done_;
    if (!error.empty() && io_error_.empty()) io_error_ = error;
    if (!io_error_.empty()) requests_.clear();
    io_cv_.notify_all();
  }
}

void FileOut::submit(std::size_t n, std::uint64_t truncate_to) {
  std::unique_lock lock(io_mutex_);
  if (!io_error_.empty()) throw McapError(io_error_);
  requests_.push_back({buffers_[cur_].get(), n, stage_offset_, truncate_to});
  ++sent_;
  io_cv_.notify_all();
  // Request k used buffer k % kBuffers: the next one is free once request sent_ - kBuffers
  // is done.
  io_cv_.wait(lock, [&] { return done_ + kBuffers > sent_ || !io_error_.empty(); });
  if (!io_error_.empty()) throw McapError(io_error_);
  cur_ = static_cast<std::size_t>(sent_ % kBuffers);
}

void FileOut::drain() {
  std::unique_lock lock(io_mutex_);
  io_cv_.wait(lock, [&] { return done_ == sent_ || !io_error_.empty(); });
  if (!io_error_.empty()) throw McapError(io_error_);
}

void FileOut::stage(const std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const std::size_t take = std::min(n, kStageBytes - staged_);
    std::memcpy(buffers_[cur_].get() + staged_, p, take);
    staged_ += take;
    p += take;
    n -= take;
    if (staged_ == kStageBytes) {
      submit(kStageBytes, 0);
      stage_offset_ += kStageBytes;
      staged_ = 0;
    }
  }
}

void FileOut::write(const void* data, std::size_t n) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  if (mode_ == FileIo::kDirect) {
    stage(p, n);
  } else {
    write_all(p, n);
  }
  size_ += n;
}

void FileOut::writev(const iovec* iov, std::size_t count) {
  if (mode_ == FileIo::kDirect) {
    for (std::size_t i = 0; i < count; ++i) write(iov[i].iov_base, iov[i].iov_len);
    return;
  }
  // Buffered: the whole list in as few system calls as the kernel takes.
  std::size_t first = 0;
  std::size_t done_in_first = 0;
  while (first < count) {
    iovec part[IOV_MAX];
    std::size_t n = 0;
    for (std::size_t i = first; i < count && n < IOV_MAX; ++i, ++n) {
      part[n] = iov[i];
      if (i == first) {
        part[n].iov_base = static_cast<std::uint8_t*>(part[n].iov_base) + done_in_first;
        part[n].iov_len -= done_in_first;
      }
    }
    const ssize_t r = ::writev(fd_, part, static_cast<int>(n));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) fail("cannot write");
    size_ += static_cast<std::uint64_t>(r);
    auto done = static_cast<std::size_t>(r) + done_in_first;
    while (first < count && done >= iov[first].iov_len) done -= iov[first++].iov_len;
    done_in_first = done;
  }
}

// The staged bytes go out now: whole blocks as they are, an unaligned tail as a block
// padded with zeros, with the file cut back to its length after it. The tail moves to
// the front of the next buffer, whose first write puts it out again in full.
void FileOut::settle() {
  if (mode_ != FileIo::kDirect || staged_ == 0) return;
  const std::size_t whole = staged_ / kAlign * kAlign;
  const std::size_t tail = staged_ - whole;
  std::uint8_t* old = buffers_[cur_].get();
  if (tail > 0) std::memset(old + staged_, 0, kAlign - tail);
  submit(whole + (tail > 0 ? kAlign : 0), tail > 0 ? size_ : 0);
  // The old buffer is only read while in flight, so its tail can be copied out of it.
  if (tail > 0) std::memcpy(buffers_[cur_].get(), old + whole, tail);
  stage_offset_ += whole;
  staged_ = tail;
}

void FileOut::close() {
  if (fd_ < 0) return;
  if (mode_ == FileIo::kDirect) {
    settle();
    drain();
  }
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0) fail("cannot close");
}

}  // namespace tweezers::record
