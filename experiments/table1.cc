#include "experiments/table1.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "framework/input_error.h"
#include "framework/yaml_util.h"
#include "opencv2/core.hpp"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"
#include "predictors/predictor_factory.h"

namespace mpteb {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string>& PaperScenarios() {
  static const std::vector<std::string> s = {
      "reverse_direction", "multi_persons", "corridor", "turn_right"};
  return s;
}

const std::vector<std::string>& PaperPlanners() {
  // hteb beside the paper's three: MP-TEB runs on it, so its row separates
  // what the homotopy classes do from what the social terms do.
  static const std::vector<std::string> p = {"dwa", "teb", "hteb", "mpteb"};
  return p;
}

// Table 1 of the paper (means of 10 Gazebo runs): length m, time s, min
// human-robot distance m.
struct PaperRow {
  double length, time, min_hr;
};
const std::map<std::string, PaperRow>& PaperRows() {
  static const std::map<std::string, PaperRow> rows = {
      {"reverse_direction|dwa", {8.01, 24.04, 0.22}},
      {"reverse_direction|teb", {7.89, 22.76, 0.47}},
      {"reverse_direction|mpteb", {7.23, 20.01, 0.64}},
      {"multi_persons|dwa", {8.11, 26.33, 0.29}},
      {"multi_persons|teb", {7.57, 25.16, 0.46}},
      {"multi_persons|mpteb", {6.73, 23.80, 0.36}},
      {"corridor|dwa", {7.75, 23.12, 0.40}},
      {"corridor|teb", {6.95, 24.94, 0.39}},
      {"corridor|mpteb", {7.11, 24.46, 0.79}},
      {"turn_right|dwa", {6.97, 23.12, 0.34}},
      {"turn_right|teb", {7.07, 22.62, 0.29}},
      {"turn_right|mpteb", {6.54, 21.38, 0.83}},
  };
  return rows;
}

// Column name -> (metric, statistic) of table1.csv.
struct Column {
  std::string name;
  std::string metric;
  enum Stat { kMean, kStd, kSum } stat;
};

const std::vector<Column>& Columns() {
  static const std::vector<Column> columns = {
      {"success_rate", "success", Column::kMean},
      {"collisions", "collisions", Column::kSum},
      {"path_length_m_mean", "path_length_m", Column::kMean},
      {"path_length_m_std", "path_length_m", Column::kStd},
      {"total_time_s_mean", "total_time_s", Column::kMean},
      {"total_time_s_std", "total_time_s", Column::kStd},
      {"min_hr_center_m_mean", "min_hr_center_m", Column::kMean},
      {"min_hr_surface_m_mean", "min_hr_surface_m", Column::kMean},
      {"min_hr_surface_m_std", "min_hr_surface_m", Column::kStd},
      // Extras.
      {"min_hr_center_m_std", "min_hr_center_m", Column::kStd},
      {"timeout_rate", "timeout", Column::kMean},
      {"intimate_time_s_mean", "intimate_time_s", Column::kMean},
      {"personal_time_s_mean", "personal_time_s", Column::kMean},
      {"social_time_s_mean", "social_time_s", Column::kMean},
      {"path_irregularity_rad_mean", "path_irregularity_rad", Column::kMean},
      {"linear_jerk_mean", "linear_jerk", Column::kMean},
      {"angular_jerk_mean", "angular_jerk", Column::kMean},
      {"mean_planning_ms_mean", "mean_planning_ms", Column::kMean},
      {"max_planning_ms_mean", "max_planning_ms", Column::kMean},
      {"cycles_infeasible_mean", "cycles_infeasible", Column::kMean},
  };
  return columns;
}

struct Cell {
  std::string scenario, planner;
  std::vector<const RunRow*> rows;
};

std::vector<Cell> Cells(const RunTable& table) {
  std::vector<Cell> cells;
  std::map<std::string, size_t> index;
  for (const RunRow& row : table.rows) {
    const std::string key = row.scenario + "|" + row.planner;
    auto it = index.find(key);
    if (it == index.end()) {
      index[key] = cells.size();
      cells.push_back({row.scenario, row.planner, {}});
      it = index.find(key);
    }
    cells[it->second].rows.push_back(&row);
  }
  return cells;
}

// NaN when the metric is not reported.
double Statistic(const RunTable& table, const Cell& cell, const Column& c) {
  const auto it =
      std::find(table.metric_names.begin(), table.metric_names.end(), c.metric);
  if (it == table.metric_names.end() || cell.rows.empty()) return NAN;
  const size_t m = it - table.metric_names.begin();
  double sum = 0.0;
  for (const RunRow* r : cell.rows) sum += r->metrics[m];
  if (c.stat == Column::kSum) return sum;
  const double mean = sum / cell.rows.size();
  if (c.stat == Column::kMean) return mean;
  if (cell.rows.size() < 2) return 0.0;
  double squares = 0.0;
  for (const RunRow* r : cell.rows) {
    squares += (r->metrics[m] - mean) * (r->metrics[m] - mean);
  }
  return std::sqrt(squares / (cell.rows.size() - 1));
}

double Get(const RunTable& table, const Cell& cell, const std::string& name) {
  for (const Column& c : Columns()) {
    if (c.name == name) return Statistic(table, cell, c);
  }
  return NAN;
}

std::string Fixed(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

std::string MarkdownTable(const RunTable& table) {
  std::ostringstream out;
  out << "| scenario | planner | runs | success | collisions | length m "
         "(paper) | time s (paper) | min H-R centre m | min H-R surface m "
         "(paper) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Cell& cell : Cells(table)) {
    double length = NAN;
    double time = NAN;
    double min_hr = NAN;
    PaperTable1(cell.scenario, cell.planner, &length, &time, &min_hr);
    out << "| " << cell.scenario << " | " << cell.planner << " | "
        << cell.rows.size() << " | "
        << Fixed(100.0 * Get(table, cell, "success_rate"), 0) << "% | "
        << Fixed(Get(table, cell, "collisions"), 0) << " | "
        << Fixed(Get(table, cell, "path_length_m_mean"), 2) << " ± "
        << Fixed(Get(table, cell, "path_length_m_std"), 2) << " ("
        << Fixed(length, 2) << ") | "
        << Fixed(Get(table, cell, "total_time_s_mean"), 2) << " ± "
        << Fixed(Get(table, cell, "total_time_s_std"), 2) << " ("
        << Fixed(time, 2) << ") | "
        << Fixed(Get(table, cell, "min_hr_center_m_mean"), 2) << " ± "
        << Fixed(Get(table, cell, "min_hr_center_m_std"), 2) << " | "
        << Fixed(Get(table, cell, "min_hr_surface_m_mean"), 2) << " ± "
        << Fixed(Get(table, cell, "min_hr_surface_m_std"), 2) << " ("
        << Fixed(min_hr, 2) << ") |\n";
  }
  return out.str();
}

}  // namespace

std::string DefaultTable1Predictor() { return HaveSocialGan() ? "sgan" : "cv"; }

ExperimentSpec Table1Spec(const Table1Options& options) {
  ExperimentSpec spec;
  spec.name = "table1";
  spec.source = "built-in Table 1 experiment";
  for (const std::string& s : PaperScenarios()) {
    spec.scenario_files.push_back(
        (fs::path(DefaultScenarioDirectory()) / (s + ".yaml")).string());
  }
  spec.planners = PaperPlanners();
  for (int i = 1; i <= options.num_seeds; ++i) spec.seeds.push_back(i);
  spec.predictors = {options.predictor.empty() ? DefaultTable1Predictor()
                                               : options.predictor};
  spec.perceptions = {options.perception};
  const std::string params =
      (fs::path(DefaultScenarioDirectory()).parent_path() /
       "table1_params.yaml")
          .string();
  spec.params = LoadYamlFile(params);
  return spec;
}

bool PaperTable1(const std::string& scenario, const std::string& planner,
                 double* length, double* time, double* min_hr) {
  const auto it = PaperRows().find(scenario + "|" + planner);
  if (it == PaperRows().end()) return false;
  *length = it->second.length;
  *time = it->second.time;
  *min_hr = it->second.min_hr;
  return true;
}

void WriteTable1(const RunTable& table, const std::string& directory) {
  fs::create_directories(directory);
  const std::string csv_path = (fs::path(directory) / "table1.csv").string();
  std::ofstream csv(csv_path);
  if (!csv) throw InputError(csv_path + ": cannot write file");
  csv << "scenario,planner,runs";
  for (const Column& c : Columns()) csv << "," << c.name;
  csv << "\n";
  csv.precision(6);
  for (const Cell& cell : Cells(table)) {
    csv << cell.scenario << "," << cell.planner << "," << cell.rows.size();
    for (const Column& c : Columns()) {
      const double v = Statistic(table, cell, c);
      csv << ",";
      if (std::isnan(v)) {
        csv << "nan";
      } else {
        csv << v;
      }
    }
    csv << "\n";
  }

  const std::string md_path = (fs::path(directory) / "table1.md").string();
  std::ofstream md(md_path);
  if (!md) throw InputError(md_path + ": cannot write file");
  md << "# Table 1 of the paper, reproduced\n\n"
     << "Our figures are mean ± sample standard deviation over the runs of "
        "each cell, in our simulator; the paper's means (Gazebo, 10 runs) "
        "are in parentheses.  The paper does not say whether its minimum "
        "human-robot distance is centre-to-centre or surface-to-surface; we "
        "report both and put the paper's figure beside the surface one.  "
        "Collisions are totals over the runs.  Every run is in runs.csv.\n\n"
     << MarkdownTable(table);
}

void PrintTable1(const RunTable& table) {
  std::printf("%s", MarkdownTable(table).c_str());
  std::fflush(stdout);
}

std::vector<std::string> ComposeTable1Figures(const RunTable& table,
                                              const std::string& runs_directory,
                                              const std::string& directory) {
  constexpr int kPanelWidth = 800;  // px
  std::vector<std::string> written;
  std::map<std::string, std::vector<const RunRow*>> first_of;  // scenario
  std::map<std::string, uint64_t> first_seed;
  for (const RunRow& r : table.rows) {
    if (!first_seed.count(r.scenario)) first_seed[r.scenario] = r.seed;
    if (r.seed == first_seed[r.scenario]) first_of[r.scenario].push_back(&r);
  }
  for (const auto& [scenario, rows] : first_of) {
    std::vector<cv::Mat> panels;
    for (const RunRow* r : rows) {
      const std::string dir = EpisodeDirectory(runs_directory, *r);
      cv::Mat image = cv::imread((fs::path(dir) / "episode.png").string());
      if (image.empty()) continue;
      // Each panel is its episode.png (axes, caption with the planner and
      // the outcome, legend) at most kPanelWidth wide.
      if (image.cols > kPanelWidth) {
        const double scale = static_cast<double>(kPanelWidth) / image.cols;
        cv::resize(image, image, cv::Size(), scale, scale, cv::INTER_AREA);
      }
      panels.push_back(image);
    }
    if (panels.empty()) continue;
    // Two panels per row, so that four planners read at 1600 px.
    int width = 0, height = 0;
    for (const cv::Mat& p : panels) {
      width = std::max(width, p.cols);
      height = std::max(height, p.rows);
    }
    const int columns = std::min<int>(2, static_cast<int>(panels.size()));
    const int grid_rows =
        (static_cast<int>(panels.size()) + columns - 1) / columns;
    const int title = 34;
    cv::Mat figure(title + grid_rows * height, columns * width, CV_8UC3,
                   cv::Scalar(255, 255, 255));
    for (size_t i = 0; i < panels.size(); ++i) {
      const int row = static_cast<int>(i) / columns;
      const int col = static_cast<int>(i) % columns;
      panels[i].copyTo(figure(cv::Rect(col * width, title + row * height,
                                       panels[i].cols, panels[i].rows)));
      if (col > 0) {
        cv::line(figure, cv::Point(col * width, title + row * height),
                 cv::Point(col * width, title + (row + 1) * height - 1),
                 cv::Scalar(200, 200, 200), 1);
      }
    }
    const std::string heading = "Table 1, " + scenario + ", seed " +
                                std::to_string(first_seed[scenario]) +
                                ": one panel per planner";
    cv::putText(figure, heading, cv::Point(10, 24), cv::FONT_HERSHEY_SIMPLEX,
                0.7, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
    const std::string path =
        (fs::path(directory) / ("fig_" + scenario + ".png")).string();
    if (!cv::imwrite(path, figure)) {
      throw InputError(path + ": cannot write file");
    }
    written.push_back(path);
  }
  return written;
}

}  // namespace mpteb
