#include "common/assets_dir.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace vsgrasp {
namespace {

// <prefix>/share/vsgrasp/assets when the code runs from <prefix>/lib*/libvsgrasp.so; "" otherwise
std::string installed_assets_dir() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&installed_assets_dir), &info) == 0 || !info.dli_fname) return "";
  const std::filesystem::path library(info.dli_fname);
  if (library.extension() != ".so" && library.filename().string().find(".so.") == std::string::npos)
    return "";
  std::error_code ec;
  const auto dir = std::filesystem::weakly_canonical(library, ec).parent_path().parent_path() / "share" /
                   "vsgrasp" / "assets";
  return !ec && std::filesystem::is_directory(dir, ec) ? dir.string() : "";
}

std::string find_assets_dir() {
  if (const char* env = std::getenv("VSGRASP_ASSETS"); env && *env) return env;
  if (std::string installed = installed_assets_dir(); !installed.empty()) return installed;
  return VSGRASP_ASSETS_DIR;
}

}  // namespace

const std::string& assets_dir() {
  static const std::string dir = find_assets_dir();
  return dir;
}

}  // namespace vsgrasp
