// The cost-term tutorial (terms/README.md) quotes files that are compiled and
// tested (examples/custom_term/, built by the ctest CustomTermExample).
// Each quote is a fenced block right after a marker line
//
//   <!-- snippet: PATH -->         the whole file, or
//   <!-- snippet: PATH NAME -->    the lines between two `// [NAME]` (or
//                                  `# [NAME]`) lines of the file, which
//                                  may be indented,
//
// PATH relative to the source tree; every quote must equal its source.

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace {

const std::string kSourceDir = MPTEB_SOURCE_DIR;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

struct Snippet {
  int line = 0;      // of the marker in the README, 1-based
  std::string path;  // relative to the source tree
  std::string name;  // empty: the whole file
  std::string code;  // the fenced block's lines, each ending in '\n'
};

// The snippets of `readme`; a marker without a fenced block after it is a
// test failure.
std::vector<Snippet> Snippets(const std::string& readme) {
  const std::string kOpen = "<!-- snippet: ";
  const std::string kClose = " -->";
  const std::vector<std::string> lines = Lines(readme);
  std::vector<Snippet> snippets;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.compare(0, kOpen.size(), kOpen) != 0) continue;
    Snippet s;
    s.line = static_cast<int>(i) + 1;
    EXPECT_GE(l.size(), kOpen.size() + kClose.size()) << "line " << s.line;
    EXPECT_EQ(l.substr(l.size() - kClose.size()), kClose) << "line " << s.line;
    const std::string spec =
        l.substr(kOpen.size(), l.size() - kOpen.size() - kClose.size());
    const size_t space = spec.find(' ');
    s.path = spec.substr(0, space);
    if (space != std::string::npos) s.name = spec.substr(space + 1);
    if (i + 1 >= lines.size() || lines[i + 1].compare(0, 3, "```") != 0) {
      ADD_FAILURE() << "terms/README.md:" << s.line << ": no ``` block after it";
      continue;
    }
    size_t j = i + 2;
    for (; j < lines.size() && lines[j] != "```"; ++j) {
      s.code += lines[j] + "\n";
    }
    EXPECT_LT(j, lines.size()) << "terms/README.md:" << s.line << ": unclosed block";
    snippets.push_back(s);
    i = j;
  }
  return snippets;
}

// `line` without its leading spaces.
std::string Unindented(const std::string& line) {
  const size_t start = line.find_first_not_of(' ');
  return start == std::string::npos ? "" : line.substr(start);
}

// The region `name` of a file's text: the lines strictly between its two
// marker lines (indented or not); empty with `found` false when there are
// not two.
std::string Region(const std::string& text, const std::string& name,
                   bool* found) {
  const std::vector<std::string> lines = Lines(text);
  std::vector<size_t> markers;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string l = Unindented(lines[i]);
    if (l == "// [" + name + "]" || l == "# [" + name + "]") {
      markers.push_back(i);
    }
  }
  *found = markers.size() == 2;
  if (!*found) return "";
  std::string region;
  for (size_t i = markers[0] + 1; i < markers[1]; ++i) {
    region += lines[i] + "\n";
  }
  return region;
}

TEST(ReadmeSnippets, EveryQuoteEqualsItsSource) {
  const std::string readme = ReadFile(kSourceDir + "/terms/README.md");
  ASSERT_FALSE(readme.empty());
  const std::vector<Snippet> snippets = Snippets(readme);
  // The cost-term tutorial: the edge, the term, its registration, its
  // test and the program at least.
  EXPECT_GE(snippets.size(), 5u);
  for (const Snippet& s : snippets) {
    const std::string text = ReadFile(kSourceDir + "/" + s.path);
    ASSERT_FALSE(text.empty())
        << "terms/README.md:" << s.line << ": no file " << s.path;
    std::string source = text;
    if (!s.name.empty()) {
      bool found = false;
      source = Region(text, s.name, &found);
      ASSERT_TRUE(found) << "terms/README.md:" << s.line << ": " << s.path
                         << " has not exactly two [" << s.name << "] lines";
    }
    EXPECT_EQ(s.code, source)
        << "terms/README.md:" << s.line << ": the quote of " << s.path << " "
        << s.name << " differs from the file";
  }
}

TEST(ReadmeSnippets, ARegionIsBetweenItsTwoMarkers) {
  bool found = false;
  EXPECT_EQ(Region("a\n// [x]\nb\nc\n// [x]\nd\n", "x", &found), "b\nc\n");
  EXPECT_TRUE(found);
  EXPECT_EQ(Region("# [y]\ne\n# [y]\n", "y", &found), "e\n");
  EXPECT_TRUE(found);
  EXPECT_EQ(Region("{\n  // [z]\n  f();\n  // [z]\n}\n", "z", &found),
            "  f();\n");
  EXPECT_TRUE(found);
  Region("// [x]\nb\n", "x", &found);
  EXPECT_FALSE(found);
  const std::vector<Snippet> s =
      Snippets("text\n<!-- snippet: a/b.h x -->\n```cpp\nint i;\n```\n");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].path, "a/b.h");
  EXPECT_EQ(s[0].name, "x");
  EXPECT_EQ(s[0].code, "int i;\n");
  EXPECT_EQ(s[0].line, 2);
}

}  // namespace
