// A C symbol that names the library's version, for a program that loads libvsgrasp.so at run time.
#include "common/build_info.h"

extern "C" const char* vsgrasp_library_version() {
  static const std::string line = vsgrasp::version_line();
  return line.c_str();
}
