// A scene file may come from someone else: its text reaches gnuplot as titles and labels, and its output
// folder names the PNGs. gnuplot runs shell commands from a line starting with '!', from system() and
// from backquotes inside double-quoted strings, so each of these is tried here and must draw, not run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "src/report/gnuplot_figure.hpp"

namespace wallforce {
namespace {

namespace fs = std::filesystem;

// Each hostile text tries to create a marker file in `dir` by a different gnuplot route.
std::vector<std::string> hostile_texts(const fs::path& dir) {
  const std::string m = dir.string() + "/PWNED";
  return {"x\"\n!touch " + m + "1\n",                      // the reproducer: end the string and the line
          "x'\n!touch " + m + "2\n",                        // the same with a single quote
          "`touch " + m + "3`",                             // backquote substitution (double-quoted strings)
          "x'.system('touch " + m + "4').'",                // string concatenation with system()
          "x\" . system(\"touch " + m + "5\") . \"",         // the same, double-quoted
          "x\r!touch " + m + "6\r",                         // carriage returns
          "@x \\\" \\n\n; system('touch " + m + "7')"};     // macro, escapes and a statement separator
}

// The marker files a hostile text would create (a folder name with '/' makes folders, not markers).
bool any_marker(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename().string().rfind("PWNED", 0) == 0) return true;
  return false;
}

bool is_whole_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes.size() > 20 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
         bytes.compare(bytes.size() - 8, 4, "IEND") == 0;
}

TEST(GnuplotFigure, QuotedTextIsOneSingleQuotedStringWithoutControlCharacters) {
  for (const std::string& text : hostile_texts("/tmp")) {
    const std::string q = gnuplot_quoted(text);
    ASSERT_GE(q.size(), 2u);
    EXPECT_EQ(q.front(), '\'');
    EXPECT_EQ(q.back(), '\'');
    const std::string inner = q.substr(1, q.size() - 2);
    for (std::size_t i = 0; i < inner.size(); ++i) {
      const auto u = static_cast<unsigned char>(inner[i]);
      EXPECT_FALSE(u < 0x20 || u == 0x7f) << "control character in " << q;
      if (inner[i] == '\'') {  // every quote inside is doubled, so none closes the string
        ASSERT_LT(i + 1, inner.size()) << q;
        EXPECT_EQ(inner[i + 1], '\'') << q;
        ++i;
      }
    }
  }
  EXPECT_EQ(gnuplot_quoted("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_plain_text("a_b^{c}"), "a\\_b\\^\\{c\\}");
}

TEST(GnuplotFigure, TheScriptNamesNoFile) {
  Figure fig{"/some/where/secret_name.png", "t", "x", "y"};
  fig.series.emplace_back("s", std::vector<double>{1, 2}, std::vector<double>{3, 4});
  EXPECT_EQ(gnuplot_script(fig).find("secret_name"), std::string::npos);
}

TEST(GnuplotFigure, HostileTitlesLabelsAndFolderNamesAreDrawnNotRun) {
  const fs::path dir = fs::temp_directory_path() / ("wallforce_gnuplot_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<std::string> texts = hostile_texts(dir);
  // A folder name with a newline, quotes, a backquote and a '!' line, as `--out` or scene.output_dir can give.
  const fs::path folder = dir / ("out\n!touch " + dir.string() + "/PWNED_folder\n'\"`touch " + dir.string() + "/PWNED_bq`");
  std::vector<Figure> figures;
  for (std::size_t k = 0; k < texts.size(); ++k) {
    Figure fig{folder / ("figure_" + std::to_string(k) + ".png"), texts[k], texts[(k + 1) % texts.size()],
               gnuplot_plain_text(texts[(k + 2) % texts.size()])};
    fig.series.emplace_back(texts[(k + 3) % texts.size()], std::vector<double>{1, 2, 3}, std::vector<double>{1, 4, 9});
    figures.push_back(fig);
  }
  std::string error;
  const bool drawn = render_figures(figures, error);
  if (!drawn && error.find("not installed") != std::string::npos) GTEST_SKIP() << error;
  ASSERT_TRUE(drawn) << error;
  EXPECT_FALSE(any_marker(dir)) << "a hostile text ran a command";
  for (const Figure& fig : figures) EXPECT_TRUE(is_whole_png(fig.png)) << fig.png;
  for (const auto& entry : fs::directory_iterator(folder))  // no temporary left beside the pictures
    EXPECT_EQ(entry.path().extension(), ".png") << entry.path();
  fs::remove_all(dir);
}

TEST(GnuplotFigure, AFolderThatCannotBeWrittenLeavesNoPictureAndSaysWhy) {
  const fs::path dir = fs::temp_directory_path() / ("wallforce_gnuplot_file_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "not_a_folder") << "x";
  Figure ok{dir / "first.png", "t", "x", "y"};
  ok.series.emplace_back("s", std::vector<double>{1, 2}, std::vector<double>{3, 4});
  Figure bad = ok;
  bad.png = dir / "not_a_folder" / "second.png";
  std::string error;
  EXPECT_FALSE(render_figures({ok, bad}, error));
  EXPECT_NE(error.find("second.png"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir / "first.png"));  // all or nothing
  for (const auto& entry : fs::directory_iterator(dir)) EXPECT_EQ(entry.path().filename(), "not_a_folder");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wallforce
