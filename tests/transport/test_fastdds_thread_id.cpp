// An executable that links row::fastdds_tid_cache answers syscall(SYS_gettid) from a per-thread cache
// (src/transport/fastdds/tid_cache.cpp, docs/performance.md "Lockstep speed"): the answer must be the kernel's
// id of the calling thread in every thread and in a child after fork(), and every other system call must pass through
// unchanged, results and errno included.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <thread>

namespace {

long kernel_tid() { return static_cast<long>(::gettid()); }  // glibc's gettid() does not go through syscall()

TEST(FastddsThreadIdCache, TheExecutableDefinesSyscall) {
  EXPECT_NE(::dlsym(RTLD_DEFAULT, "syscall"), ::dlsym(RTLD_NEXT, "syscall"));
}

TEST(FastddsThreadIdCache, AnswersTheCallingThreadsId) {
  EXPECT_EQ(::syscall(SYS_gettid), kernel_tid());
  EXPECT_EQ(::syscall(SYS_gettid), kernel_tid());  // the cached answer
  long in_thread = 0;
  long kernel_in_thread = 0;
  std::thread other([&] {
    in_thread = ::syscall(SYS_gettid);
    kernel_in_thread = kernel_tid();
  });
  other.join();
  EXPECT_EQ(in_thread, kernel_in_thread);
  EXPECT_NE(in_thread, ::syscall(SYS_gettid));
}

TEST(FastddsThreadIdCache, AChildAfterForkGetsItsOwnId) {
  ASSERT_EQ(::syscall(SYS_gettid), kernel_tid());  // cached in the parent before the fork
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(::syscall(SYS_gettid) == kernel_tid() && kernel_tid() == ::getpid() ? 0 : 1);
  int status = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds{10};
  while (::waitpid(child, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(child, SIGKILL);
      (void)::waitpid(child, &status, 0);
      FAIL() << "the child did not exit within 10 s";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds{1});
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

TEST(FastddsThreadIdCache, ForwardsEveryOtherCall) {
  EXPECT_EQ(::syscall(SYS_getpid), static_cast<long>(::getpid()));
  errno = 0;
  EXPECT_EQ(::syscall(SYS_close, -1), -1);
  EXPECT_EQ(errno, EBADF);
  int fds[2] = {-1, -1};
  ASSERT_EQ(::syscall(SYS_pipe2, fds, 0), 0);  // pointer arguments reach the kernel
  const char byte = 'x';
  EXPECT_EQ(::syscall(SYS_write, fds[1], &byte, 1), 1);
  char got = 0;
  EXPECT_EQ(::syscall(SYS_read, fds[0], &got, 1), 1);
  EXPECT_EQ(got, 'x');
  ::close(fds[0]);
  ::close(fds[1]);
}

}  // namespace
