// The thread id that Fast DDS 2.9.1 asks the kernel for, answered from a per-thread cache: row::fastdds_tid_cache,
// an object library an executable opts into (`row` does; src/transport/fastdds/CMakeLists.txt). A library that
// defined the C library's syscall() would change it for every program that links it.
#include <dlfcn.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstdarg>

// Debian's libfastrtps 2.9.1 is built with its assertions on. WriterProxy (the reliable reader's state of one remote
// writer) asserts on each of its calls that the reader's mutex belongs to the calling thread, and gets the thread id
// with syscall(SYS_gettid) each time: about 15 system calls per RTPS packet received (docs/performance.md, "Lockstep
// speed": 2.95 million in a 300-step 10-vehicle fleet, against 0.19 million sendto). On a virtual machine whose
// system calls cost microseconds they were most of the fleet's CPU. A thread's id never changes, so this definition of
// the C library's syscall() (the executable's definition comes first in the dynamic symbol look-up of the shared
// libraries) answers SYS_gettid from a per-thread cache and forwards every other call unchanged to the C library's.
// The cache is invalidated in a child after fork() (pthread_atfork); posix_spawn children exec at once.
namespace {

using SyscallFn = long (*)(long, ...);

std::atomic<unsigned> fork_generation{1};

void on_fork_child() noexcept { fork_generation.fetch_add(1, std::memory_order_relaxed); }

std::atomic<SyscallFn> resolved{nullptr};

/// @return the C library's syscall(). Resolved on first use without a function-local static: a static's guard may
/// itself wait with syscall(SYS_futex). A race resolves it twice, to the same address.
SyscallFn libc_syscall() noexcept {
  SyscallFn real = resolved.load(std::memory_order_acquire);
  if (real == nullptr) {
    real = reinterpret_cast<SyscallFn>(::dlsym(RTLD_NEXT, "syscall"));
    if (resolved.exchange(real, std::memory_order_acq_rel) == nullptr) {
      (void)::pthread_atfork(nullptr, nullptr, on_fork_child);
    }
  }
  return real;
}

struct CachedTid {
  long tid;
  unsigned generation;
};
thread_local CachedTid cached_tid{0, 0};

}  // namespace

extern "C" long syscall(long number, ...) noexcept {
  // The kernel takes at most six arguments; read six, as the C library's own syscall() does.
  std::va_list args;
  va_start(args, number);
  long a[6];
  for (long& x : a) x = va_arg(args, long);
  va_end(args);
  const SyscallFn real = libc_syscall();
  if (number == SYS_gettid) {
    const unsigned generation = fork_generation.load(std::memory_order_relaxed);
    if (cached_tid.tid <= 0 || cached_tid.generation != generation) {
      cached_tid = CachedTid{real(SYS_gettid), generation};
    }
    return cached_tid.tid;
  }
  return real(number, a[0], a[1], a[2], a[3], a[4], a[5]);
}
