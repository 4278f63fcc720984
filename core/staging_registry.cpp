#include "core/staging_registry.h"

#include <atomic>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

namespace skjump {
namespace {

constexpr int kSlots = 64;
struct Slot {
  std::atomic<bool> used{false};
  char path[4096] = {};
};
Slot g_slots[kSlots];
std::atomic<int> g_children[8] = {};  // 0: free
std::mutex g_slots_mutex;  // between threads that register; the handler only reads `used`

struct LinuxDirent64 {  // the record getdents64 fills (linux/dirent.h)
  unsigned long long d_ino;
  long long d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[1];
};

bool IsDotEntry(const char* name) { return name[0] == '.' && (name[1] == 0 || (name[1] == '.' && name[2] == 0)); }

void RemoveTreeAt(int parent_fd, const char* name, int depth) {
  if (::unlinkat(parent_fd, name, 0) == 0 || depth > 16) return;
  const int fd = ::openat(parent_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  bool found = true;
  while (found) {  // entries removed while listing can hide others: list again until empty
    found = false;
    ::lseek(fd, 0, SEEK_SET);
    char buffer[2048];
    long n = 0;
    while ((n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer)) > 0) {
      for (long offset = 0; offset < n;) {
        const auto* entry = reinterpret_cast<const LinuxDirent64*>(buffer + offset);
        offset += entry->d_reclen;
        if (IsDotEntry(entry->d_name)) continue;
        found = true;
        RemoveTreeAt(fd, entry->d_name, depth + 1);
      }
    }
    if (n < 0) break;
  }
  ::close(fd);
  ::unlinkat(parent_fd, name, AT_REMOVEDIR);
}

void OnStopSignal(int signal_number) {
  for (std::atomic<int>& child : g_children) {
    const int pid = child.load(std::memory_order_acquire);
    if (pid <= 0) continue;
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }
  for (Slot& slot : g_slots)
    if (slot.used.load(std::memory_order_acquire)) RemoveTreeSignalSafe(slot.path);
  std::signal(signal_number, SIG_DFL);  // then die of the signal as the caller expects
  std::raise(signal_number);
}

void InstallHandlers() {
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction current {};
    if (::sigaction(signal_number, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
    struct sigaction action {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    ::sigaction(signal_number, &action, nullptr);
  }
}

}  // namespace

void RemoveTreeSignalSafe(const char* path) { RemoveTreeAt(AT_FDCWD, path, 0); }

int RegisterStaging(const std::filesystem::path& path) {
  static std::once_flag installed;
  std::call_once(installed, InstallHandlers);
  const std::string text = std::filesystem::absolute(path).string();
  if (text.size() >= sizeof(Slot::path)) return -1;
  std::lock_guard<std::mutex> lock(g_slots_mutex);
  for (int i = 0; i < kSlots; ++i) {
    if (g_slots[i].used.load(std::memory_order_relaxed)) continue;
    std::memcpy(g_slots[i].path, text.c_str(), text.size() + 1);
    g_slots[i].used.store(true, std::memory_order_release);
    return i;
  }
  return -1;
}

void RegisterChildProcess(int pid) {
  for (std::atomic<int>& child : g_children) {
    int free = 0;
    if (child.compare_exchange_strong(free, pid)) return;
  }
}

void UnregisterChildProcess(int pid) {
  for (std::atomic<int>& child : g_children) {
    int expected = pid;
    child.compare_exchange_strong(expected, 0);
  }
}

void UnregisterStaging(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  std::lock_guard<std::mutex> lock(g_slots_mutex);
  g_slots[slot].used.store(false, std::memory_order_release);
}

}  // namespace skjump
