#pragma once
// The dashboard's threads (the camera view's encoder, the HTTP server's) run below the
// pipeline on the same cores: reading the page must not delay a frame.
namespace tweezers::monitor {

enum class Background {
  kIdle,   // SCHED_IDLE: runs only on a core nothing else wants (the JPEG encoder)
  kNice19  // SCHED_OTHER at nice 19: still served on a loaded machine (HTTP answers)
};

// Lowers the calling thread; false (errno kept) when the kernel refuses, which leaves
// the thread as it was.
bool lower_this_thread(Background how) noexcept;

}  // namespace tweezers::monitor
