#include "experiments/report.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "experiments/experiment.h"
#include "experiments/report_assets.h"
#include "framework/input_error.h"
#include "glog/logging.h"
#include "predictors/json_reader.h"

namespace mpteb {
namespace {

namespace fs = std::filesystem;

// The player template's placeholder for its episode's data script.
constexpr char kDataPlaceholder[] = "@EPISODE_DATA@";

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path.string() + ": cannot write file");
  out << text;
  if (!out) throw InputError(path.string() + ": write failed");
}

std::string Json(const std::string& text) {
  std::string out;
  AppendJsonString(text, &out);
  return out;
}

// Seven significant digits: millimetres over kilometres, a tenth of the
// bytes of full precision.
std::string Json(double x) {
  if (!std::isfinite(x)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.7g", x);
  return buffer;
}

template <typename T>
std::string JsonArray(const std::vector<T>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ",";
    out += Json(values[i]);
  }
  return out + "]";
}

// A relative path as a URL path: every byte outside the unreserved set and
// '/' percent-encoded, so a folder name with '#', '?' or a space still links.
std::string UrlPath(const fs::path& path) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const unsigned char c : path.generic_string()) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' ||
        c == '/') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

// The folder's own name, also when given as "." or with a trailing '/'.
std::string FolderName(const fs::path& dir) {
  fs::path path = fs::absolute(dir).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  return path.filename().string();
}

// A CSV file as its header and rows of fields.  Fields may be quoted ("",
// a doubled quote inside), as cycles.csv's reason is; every row must have
// the header's number of fields.
struct Csv {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // the file's line number of each row

  // Index of `name` in the header; InputError when it is not there.
  size_t Column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      throw InputError(path + ": line 1: no column '" + name + "'");
    }
    return it - header.begin();
  }
  // Field `column` of row `row` as a number: empty, nan or inf give NaN
  // (written as null); anything else that does not parse is an InputError.
  double Number(size_t row, size_t column) const {
    const std::string& field = rows[row][column];
    if (field.empty()) return NAN;
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(field.c_str(), &end);
    if (end != field.c_str() + field.size() || errno == ERANGE) {
      throw InputError(path + ": line " + std::to_string(lines[row]) +
                       ": column '" + header[column] + "': '" + field +
                       "' is not a number");
    }
    return value;
  }
  std::vector<double> Numbers(const std::string& name) const {
    const size_t column = Column(name);
    std::vector<double> out;
    out.reserve(rows.size());
    for (size_t r = 0; r < rows.size(); ++r) out.push_back(Number(r, column));
    return out;
  }
};

std::vector<std::string> SplitQuotedCsv(const std::string& line,
                                        const std::string& where) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c != '"') {
        fields.back() += c;
      } else if (i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else {
        quoted = false;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  if (quoted) throw InputError(where + ": a quote is not closed");
  return fields;
}

Csv ReadCsv(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read file");
  Csv csv;
  csv.path = path.string();
  std::string line;
  if (!std::getline(in, line)) throw InputError(csv.path + ": empty file");
  csv.header = SplitQuotedCsv(line, csv.path + ": line 1");
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::string where = csv.path + ": line " + std::to_string(number);
    std::vector<std::string> fields = SplitQuotedCsv(line, where);
    if (fields.size() != csv.header.size()) {
      throw InputError(where + ": " + std::to_string(fields.size()) +
                       " fields, the header has " +
                       std::to_string(csv.header.size()));
    }
    csv.rows.push_back(std::move(fields));
    csv.lines.push_back(number);
  }
  return csv;
}

// A JSON file checked by the tree's reader and passed on as it is (JSON is
// a JavaScript expression); "null" when it is absent.
std::string JsonFileOrNull(const fs::path& path) {
  if (!fs::is_regular_file(path)) return "null";
  const std::string text = ReadText(path);
  ParseJson(text, path.string());
  return text;
}

// trajectory.csv: the robot's true state per step and every person's
// position (null while absent).
std::string TrajectoryJson(const fs::path& path) {
  const Csv csv = ReadCsv(path);
  std::string out = "{";
  for (const char* name : {"t", "x", "y", "theta", "v", "omega"}) {
    out += Json(std::string(name)) + ":" + JsonArray(csv.Numbers(name)) + ",";
  }
  out += "\"people\":[";
  bool first = true;
  for (size_t c = 6; c < csv.header.size(); ++c) {
    const std::string& name = csv.header[c];
    const bool x_column = name.size() > 3 && name[0] == 'p' &&
                          name.compare(name.size() - 2, 2, "_x") == 0;
    if (!x_column) continue;
    const std::string id = name.substr(1, name.size() - 3);
    char* end = nullptr;
    const long value = std::strtol(id.c_str(), &end, 10);
    if (id.empty() || end != id.c_str() + id.size()) {
      throw InputError(csv.path + ": line 1: column '" + name +
                       "': expected p<id>_x with an integer id");
    }
    out += first ? "" : ",";
    first = false;
    out += "{\"id\":" + std::to_string(value) +
           ",\"x\":" + JsonArray(csv.Numbers(name)) +
           ",\"y\":" + JsonArray(csv.Numbers("p" + id + "_y")) + "}";
  }
  return out + "]}";
}

// cycles.csv, column by column; also the cycles' times for bands.csv.
std::string CyclesJson(const fs::path& path, std::vector<double>* times) {
  const Csv csv = ReadCsv(path);
  std::string out = "{";
  for (const char* name :
       {"t", "x", "y", "theta", "v", "omega", "cmd_v", "cmd_omega",
        "planning_ms", "prediction_ms", "num_people"}) {
    out += Json(std::string(name)) + ":" + JsonArray(csv.Numbers(name)) + ",";
  }
  for (const char* name : {"status", "reason"}) {
    const size_t column = csv.Column(name);
    std::vector<std::string> values;
    for (const auto& row : csv.rows) values.push_back(row[column]);
    out += Json(std::string(name)) + ":" + JsonArray(values) + ",";
  }
  out.back() = '}';
  *times = csv.Numbers("t");
  for (size_t i = 0; i < times->size(); ++i) {
    if (!std::isfinite((*times)[i]) ||
        (i > 0 && (*times)[i] <= (*times)[i - 1])) {
      throw InputError(csv.path + ": line " + std::to_string(csv.lines[i]) +
                       ": column 't': the cycles' times must increase");
    }
  }
  return out;
}

// One cycle of bands.csv: the band's points and each person's predicted
// futures.
struct CycleBands {
  std::vector<double> band;  // t, x, y, theta per point
  struct Person {
    std::vector<double> times;                   // of sample 0
    std::map<int, std::vector<double>> samples;  // sample -> x, y per point
  };
  std::map<int, Person> people;
};

// bands.csv grouped by cycle (the cycles of cycles.csv, in order): an array
// with one entry per cycle.
std::string BandsJson(const fs::path& path, const std::vector<double>& times) {
  const Csv csv = ReadCsv(path);
  static const std::vector<std::string> kHeader = {
      "cycle_t", "kind", "id", "sample", "t", "x", "y", "theta", "v", "omega"};
  if (csv.header != kHeader) {
    throw InputError(csv.path +
                     ": line 1: not a bands.csv header (expected "
                     "cycle_t,kind,id,sample,t,x,y,theta,v,omega)");
  }
  std::vector<CycleBands> cycles(times.size());
  size_t cycle = 0;
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    const std::string where =
        csv.path + ": line " + std::to_string(csv.lines[r]);
    const double cycle_t = csv.Number(r, 0);
    // bands.csv keeps 6 significant digits of the time, cycles.csv 9.
    const double tolerance = 1e-5 * std::max(1.0, std::abs(cycle_t));
    while (cycle < times.size() && times[cycle] < cycle_t - tolerance) ++cycle;
    if (cycle == times.size() || std::abs(times[cycle] - cycle_t) > tolerance) {
      throw InputError(where + ": column 'cycle_t': " + csv.rows[r][0] +
                       " is the time of no cycle of cycles.csv (or the "
                       "rows are out of order)");
    }
    const std::string& kind = csv.rows[r][1];
    CycleBands& c = cycles[cycle];
    if (kind == "band") {
      for (size_t column : {4, 5, 6, 7})
        c.band.push_back(csv.Number(r, column));
    } else if (kind == "person") {
      const double id = csv.Number(r, 2);
      const double sample = csv.Number(r, 3);
      if (!std::isfinite(id) || !std::isfinite(sample) || sample < 0 ||
          id != std::floor(id) || sample != std::floor(sample)) {
        throw InputError(where +
                         ": a person row needs an integer id and "
                         "sample");
      }
      CycleBands::Person& p = c.people[static_cast<int>(id)];
      if (sample == 0) p.times.push_back(csv.Number(r, 4));
      std::vector<double>& points = p.samples[static_cast<int>(sample)];
      points.push_back(csv.Number(r, 5));
      points.push_back(csv.Number(r, 6));
    } else {
      throw InputError(where + ": column 'kind': '" + kind +
                       "' (expected band or person)");
    }
  }
  std::string out = "[";
  for (size_t i = 0; i < cycles.size(); ++i) {
    if (i > 0) out += ",\n";
    out += "{\"band\":" + JsonArray(cycles[i].band) + ",\"people\":[";
    bool first = true;
    for (const auto& [id, person] : cycles[i].people) {
      out += first ? "" : ",";
      first = false;
      out += "{\"id\":" + std::to_string(id) +
             ",\"t\":" + JsonArray(person.times) + ",\"samples\":[";
      bool first_sample = true;
      for (const auto& [k, points] : person.samples) {
        out += first_sample ? "" : ",";
        first_sample = false;
        out += JsonArray(points);
      }
      out += "]}";
    }
    out += "]}";
  }
  return out + "]";
}

// An episode of the summary: its folder and its player's page, if any.
struct EpisodeEntry {
  fs::path dir;      // absolute or as given
  std::string name;  // shown: the folder relative to DIR
  std::string page;  // episode_<run>.html; empty without a player
  std::string note;  // why there is no player
};

// Writes report/episode_<run>.html and report/data/episode_<run>.js for an
// episode folder with a cycles.csv; otherwise fills in the note.
void WriteEpisodePlayer(const fs::path& dir, const fs::path& report, int run,
                        const std::string& title, EpisodeEntry* entry) {
  if (!fs::is_regular_file(dir / "cycles.csv")) {
    entry->note =
        fs::is_directory(dir) ? "no cycles.csv: no player" : "no episode files";
    return;
  }
  std::vector<double> times;
  const std::string cycles = CyclesJson(dir / "cycles.csv", &times);
  const bool has_trajectory = fs::is_regular_file(dir / "trajectory.csv");
  const bool has_bands = fs::is_regular_file(dir / "bands.csv");
  const fs::path relative = fs::relative(dir, report);
  std::string data =
      "window.MPTEB_EPISODE = {\n\"title\":" + Json(title) +
      ",\n\"folder\":" + Json(UrlPath(relative)) + ",\n\"episode_png\":" +
      (fs::is_regular_file(dir / "episode.png")
           ? Json(UrlPath(relative / "episode.png"))
           : std::string("null")) +
      ",\n\"metrics\":" + JsonFileOrNull(dir / "metrics.json") +
      ",\n\"world\":" + JsonFileOrNull(dir / "world.json") +
      ",\n\"trajectory\":" +
      (has_trajectory ? TrajectoryJson(dir / "trajectory.csv")
                      : std::string("null")) +
      ",\n\"cycles\":" + cycles + ",\n\"bands\":" +
      (has_bands ? BandsJson(dir / "bands.csv", times) : std::string("null")) +
      "\n};\n";
  const std::string stem = "episode_" + std::to_string(run);
  WriteText(report / "data" / (stem + ".js"), data);
  std::string page = ReportAssets().at("player.html");
  const size_t at = page.find(kDataPlaceholder);
  CHECK(at != std::string::npos) << "player.html lacks " << kDataPlaceholder;
  page.replace(at, sizeof(kDataPlaceholder) - 1, "data/" + stem + ".js");
  WriteText(report / (stem + ".html"), page);
  entry->page = stem + ".html";
}

// The tables, headings and paragraphs of a markdown file (summary.md,
// table1.md) as blocks: {"h": ...}, {"p": ...} or {"table": {"header",
// "rows"}}.
std::string MarkdownBlocksJson(const fs::path& path) {
  std::istringstream in(ReadText(path));
  std::string line;
  std::vector<std::string> blocks;
  std::vector<std::vector<std::string>> table;
  std::string paragraph;
  const auto cells = [](const std::string& row) {
    std::vector<std::string> out;
    std::string cell;
    for (size_t i = 1; i < row.size(); ++i) {
      if (row[i] == '|') {
        const size_t a = cell.find_first_not_of(' ');
        const size_t b = cell.find_last_not_of(' ');
        out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
        cell.clear();
      } else {
        cell += row[i];
      }
    }
    return out;
  };
  const auto flush = [&] {
    if (!paragraph.empty()) blocks.push_back("{\"p\":" + Json(paragraph) + "}");
    paragraph.clear();
    if (table.empty()) return;
    std::string rows = "[";
    for (size_t i = 1; i < table.size(); ++i) {
      rows += (i > 1 ? "," : "") + JsonArray(table[i]);
    }
    blocks.push_back("{\"table\":{\"header\":" + JsonArray(table[0]) +
                     ",\"rows\":" + rows + "]}}");
    table.clear();
  };
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("|", 0) == 0) {
      if (!paragraph.empty()) flush();
      // The |---|---| line under the header.
      if (line.find_first_not_of("|-: ") == std::string::npos) continue;
      table.push_back(cells(line));
    } else if (line.empty()) {
      flush();
    } else if (line[0] == '#') {
      flush();
      const size_t text = line.find_first_not_of("# ");
      blocks.push_back(
          "{\"h\":" + Json(text == std::string::npos ? "" : line.substr(text)) +
          "}");
    } else {
      if (!table.empty()) flush();
      paragraph += (paragraph.empty() ? "" : " ") + line;
    }
  }
  flush();
  std::string out = "[";
  for (size_t i = 0; i < blocks.size(); ++i) {
    out += (i > 0 ? ",\n" : "") + blocks[i];
  }
  return out + "]";
}

// The PNG files directly in DIR, as links from the report folder.
std::string FiguresJson(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".png") {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  std::string out = "[";
  for (size_t i = 0; i < names.size(); ++i) {
    out += (i > 0 ? "," : "") + std::string("{\"src\":") +
           Json(UrlPath(fs::path("..") / names[i])) +
           ",\"name\":" + Json(names[i]) + "}";
  }
  return out + "]";
}

std::string EpisodesJson(const std::vector<EpisodeEntry>& episodes,
                         const std::vector<std::string>& extra) {
  std::string out = "[";
  for (size_t i = 0; i < episodes.size(); ++i) {
    const EpisodeEntry& e = episodes[i];
    out += (i > 0 ? ",\n" : "") + std::string("{\"name\":") + Json(e.name) +
           ",\"page\":" + (e.page.empty() ? "null" : Json(e.page)) +
           ",\"note\":" + Json(e.note) + extra[i] + "}";
  }
  return out + "]";
}

}  // namespace

ReportResult WriteReport(const std::string& dir_name) {
  const fs::path dir = dir_name;
  std::error_code error;
  if (!fs::is_directory(dir, error)) {
    throw InputError(dir_name +
                     ": no such directory (expected the output "
                     "folder of mpteb run, experiment or table)");
  }
  ReportResult result;
  if (fs::is_regular_file(dir / "table1.md")) {
    result.kind = "table";
  } else if (fs::is_regular_file(dir / "runs.csv")) {
    result.kind = "experiment";
  } else if (fs::is_regular_file(dir / "metrics.json")) {
    result.kind = "episode";
  } else {
    throw InputError(dir_name +
                     ": not an output folder of mpteb: none of table1.md "
                     "(mpteb table), runs.csv (mpteb experiment or merge), "
                     "metrics.json (mpteb run) is there");
  }

  // Everything is written beside the old report and swapped in at the end,
  // so a bad input file leaves the old report as it was.
  const fs::path report = dir / "report";
  const fs::path partial = dir / "report.partial";
  fs::remove_all(partial, error);
  fs::create_directories(partial / "data", error);
  if (error) {
    throw InputError(partial.string() + ": cannot create directory (" +
                     error.message() + ")");
  }
  try {
    std::vector<EpisodeEntry> episodes;
    std::vector<std::string> extra;  // per episode: more JSON members
    std::string summary =
        "window.MPTEB_SUMMARY = {\n\"kind\":" + Json(result.kind) +
        ",\n\"folder\":" + Json(FolderName(dir));
    if (result.kind == "episode") {
      EpisodeEntry e;
      e.dir = dir;
      e.name = ".";
      WriteEpisodePlayer(dir, partial, 0, FolderName(dir), &e);
      episodes.push_back(e);
      extra.push_back("");
      summary += ",\n\"metrics\":" + JsonFileOrNull(dir / "metrics.json");
    } else {
      const fs::path markdown =
          dir / (result.kind == "table" ? "table1.md" : "summary.md");
      summary += ",\n\"blocks\":" + (fs::is_regular_file(markdown)
                                         ? MarkdownBlocksJson(markdown)
                                         : std::string("[]"));
      summary += ",\n\"markdown\":" + Json(markdown.filename().string());
      const RunTable table = ReadRunsCsv((dir / "runs.csv").string());
      summary += ",\n\"metric_names\":" + JsonArray(table.metric_names);
      for (const RunRow& row : table.rows) {
        EpisodeEntry e;
        e.dir = EpisodeDirectory((dir / "runs").string(), row);
        e.name = fs::relative(e.dir, dir).generic_string();
        const std::string title = row.scenario + " / " + row.variant + " / " +
                                  row.planner + " / seed " +
                                  std::to_string(row.seed);
        WriteEpisodePlayer(e.dir, partial, row.index, title, &e);
        episodes.push_back(e);
        extra.push_back(
            ",\"run\":" + std::to_string(row.index) + ",\"keys\":" +
            JsonArray(std::vector<std::string>{
                row.scenario, row.variant, row.planner, row.predictor,
                row.perception, std::to_string(row.seed)}) +
            ",\"metrics\":" + JsonArray(row.metrics));
      }
    }
    summary += ",\n\"figures\":" + FiguresJson(dir);
    summary += ",\n\"episodes\":" + EpisodesJson(episodes, extra) + "\n};\n";
    WriteText(partial / "data" / "summary.js", summary);
    for (const char* asset : {"index.html", "viewer.js", "viewer.css"}) {
      WriteText(partial / asset, ReportAssets().at(asset));
    }
    result.episodes = static_cast<int>(episodes.size());
    for (const EpisodeEntry& e : episodes) result.players += !e.page.empty();
  } catch (...) {
    fs::remove_all(partial, error);
    throw;
  }
  fs::remove_all(report, error);
  fs::rename(partial, report, error);
  if (error) {
    throw InputError(report.string() + ": cannot move the report into place (" +
                     error.message() + ")");
  }
  result.index_html = (report / "index.html").string();
  return result;
}

}  // namespace mpteb
