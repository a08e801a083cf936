#ifndef MPTEB_EXPERIMENTS_REPORT_H_
#define MPTEB_EXPERIMENTS_REPORT_H_

// `mpteb report DIR`: a browser viewer of an output folder of `mpteb run`,
// `mpteb experiment` (or `mpteb merge`) or `mpteb table`, written to
// DIR/report/.  The pages work from file:// without a network: the data are
// plain scripts beside them (data/*.js), no fetch(), no external files.

#include <string>

namespace mpteb {

struct ReportResult {
  std::string index_html;  // DIR/report/index.html
  std::string kind;        // "episode", "experiment" or "table"
  int episodes = 0;        // episodes listed in the summary
  int players = 0;         // of them with a player page (have cycles.csv)
};

// Writes DIR/report/ (replacing an earlier report there): index.html (the
// summary table, the figures, a link to each episode's player),
// episode_<run>.html per episode with a cycles.csv, viewer.js, viewer.css
// and data/*.js.  The folder kind is told by the files present:
// table1.md (mpteb table), else runs.csv (mpteb experiment / merge), else
// metrics.json (mpteb run).  InputError when DIR is not a directory, holds
// none of them, or a file read is malformed (naming the file, line and
// column).
ReportResult WriteReport(const std::string& dir);

}  // namespace mpteb

#endif  // MPTEB_EXPERIMENTS_REPORT_H_
