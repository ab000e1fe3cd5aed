#include "common/app/platform.hpp"

#ifdef _WIN32
#include <windows.h>
#include <shellapi.h>

#include <cstdio>
#include <string>
#include <vector>

namespace lab {

void platformStart(int& argc, char**& argv) {
  SetConsoleOutputCP(CP_UTF8);
  int n = 0;
  LPWSTR* wide = CommandLineToArgvW(GetCommandLineW(), &n);
  if (!wide) return;  // keep the CRT's argv
  static std::vector<std::string> args;
  static std::vector<char*> pointers;
  args.clear();
  for (int i = 0; i < n; ++i) {
    const int bytes = WideCharToMultiByte(CP_UTF8, 0, wide[i], -1, nullptr, 0, nullptr, nullptr);
    std::string a(size_t(bytes > 0 ? bytes - 1 : 0), '\0');
    if (bytes > 1) WideCharToMultiByte(CP_UTF8, 0, wide[i], -1, a.data(), bytes, nullptr, nullptr);
    args.push_back(a);
  }
  LocalFree(wide);
  pointers.clear();
  for (auto& a : args) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  argc = n;
  argv = pointers.data();
}

int platformFinish(int status) {
  DWORD ids[2];
  // Ours alone: the console was made for this program (Explorer), not a prompt's.
  if (status != 0 && GetConsoleProcessList(ids, 2) == 1) {
    std::fputs("\nPress Enter to close this window.\n", stderr);
    std::getchar();
  }
  return status;
}

}  // namespace lab
#else
#include <cstdlib>  // <features.h>: __GLIBC__ where the C library is glibc
#if defined(__GLIBC__)
#include <malloc.h>
#endif
namespace lab {
void platformStart(int&, char**&) {
#if defined(__GLIBC__)
  // glibc hands the top of the heap back to the system once 128 KiB lie free there, and maps
  // blocks over 128 KiB on their own (thresholds it raises only after such blocks were freed).
  // A frame allocates and frees its vertex and read-back buffers, so each frame of a process's
  // first scene grew the heap or mapped its big buffers again and paid a page fault per new
  // page: `primitives --scene polygons` alone took 1.9 ms a frame against 0.8 ms after another
  // scene. Blocks up to 32 MiB from the heap, and up to 256 MiB kept at its top, make the first
  // scene as fast as the rest; the memory is touched once and reused, the peak unchanged.
  // (Setting one threshold freezes the other at its start value: both are set.)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}
int platformFinish(int status) { return status; }
}  // namespace lab
#endif
