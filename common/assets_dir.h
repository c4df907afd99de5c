// Where the tool's data lives (robot description, shipped weights, critic, scenarios): the folder
// VSGRASP_ASSETS names when it is set; else, for an installed library, <prefix>/share/vsgrasp/assets
// beside the lib/ folder that holds this code; else the source tree's assets/ (a build tree).
#pragma once

#include <string>

namespace vsgrasp {

/// The assets folder, without a trailing slash (looked up once).
const std::string& assets_dir();

}  // namespace vsgrasp
