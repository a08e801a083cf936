#ifndef MPTEB_EXPERIMENTS_REPORT_ASSETS_H_
#define MPTEB_EXPERIMENTS_REPORT_ASSETS_H_

// The viewer's template files (experiments/report/*), embedded into the
// binary at build time (cmake/embed_files.cmake), so that the installed
// tool needs no data files.

#include <map>
#include <string>

namespace mpteb {

// File name (index.html, player.html, viewer.js, viewer.css) -> contents.
const std::map<std::string, std::string>& ReportAssets();

}  // namespace mpteb

#endif  // MPTEB_EXPERIMENTS_REPORT_ASSETS_H_
