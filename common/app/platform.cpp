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
namespace lab {
void platformStart(int&, char**&) {}
int platformFinish(int status) { return status; }
}  // namespace lab
#endif
