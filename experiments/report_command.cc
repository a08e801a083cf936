// `mpteb report DIR`: writes DIR/report/index.html, a viewer of an output
// folder of `mpteb run`, `mpteb experiment` / `mpteb merge` or `mpteb
// table` that a browser opens from file:// (experiments/report.h).  Prints
// `wrote: DIR/report/index.html` (a contract: scripts read this line).

#include <cstdio>
#include <memory>
#include <string>

#include "experiments/command.h"
#include "experiments/report.h"

namespace mpteb {

void AddReportCommand(CLI::App& app, CommandAction* selected) {
  auto dir = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "report",
      "Write DIR/report/index.html: a browser viewer of an output folder of "
      "run, experiment or table (summary, figures, a player per episode)");
  sub->add_option("DIR", *dir,
                  "Output folder of mpteb run, experiment, merge or table")
      ->required();
  sub->callback([dir, selected] {
    *selected = [dir] {
      const ReportResult result = WriteReport(*dir);
      std::printf("report: %s folder, %d episode%s, %d with a player\n",
                  result.kind.c_str(), result.episodes,
                  result.episodes == 1 ? "" : "s", result.players);
      std::printf("wrote: %s\n", result.index_html.c_str());
      return 0;
    };
  });
}

}  // namespace mpteb
