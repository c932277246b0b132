#pragma once
// The dashboard's threads (the camera view's encoder, the HTTP server's) run below the
// pipeline on the same cores: reading the page must not delay a frame. They run at
// nice 19 (SCHED_OTHER), not SCHED_IDLE: on a loaded machine SCHED_IDLE never ran the
// encoder at all (one picture in a phase of the load script at load average 45), while
// nice 19 still gets a share, and the pipeline's SCHED_FIFO threads preempt both.
namespace tweezers::monitor {

// Lowers the calling thread to nice 19; false (errno kept) when the kernel refuses,
// which leaves the thread as it was.
bool lower_this_thread() noexcept;

}  // namespace tweezers::monitor
