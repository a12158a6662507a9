// User strings on their way into gnuplot scripts and the page (reports/escape.*), and the figures'
// scripts built from a hostile run name: nothing of the name can become a gnuplot command.

#include "reports/escape.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/figure_data.hpp"
#include "reports/figures.hpp"
#include "reports/run_data.hpp"
#include "reports/synthetic_run.hpp"

namespace pdw::reports {
namespace {

namespace fs = std::filesystem;

TEST(GnuplotText, KeepsOrdinaryNamesAsWritten) {
  EXPECT_EQ(GnuplotText("p16_g4 (P 16, 25 deg, feet on, eq1) [a-b] x=1 50% #3"),
            "p16_g4 (P 16, 25 deg, feet on, eq1) [a-b] x=1 50% #3");
}

TEST(GnuplotText, ReplacesEveryByteThatGnuplotGivesAMeaning) {
  // Quotes end a literal, a newline ends the command, backquotes and `system` run shell commands,
  // `@` expands macros, a backslash continues a line.
  EXPECT_EQ(GnuplotText("a'b\"c`d\\e@f$g\nh\ri\tj"), "a?b?c?d?e?f?g?h?i?j");
  EXPECT_EQ(GnuplotText(std::string("a\0b", 3)), "a?b");
  EXPECT_EQ(GnuplotText("\x7f\x1b"), "??");
}

TEST(GnuplotText, KeepsValidUtf8AndReplacesEachInvalidByte) {
  EXPECT_EQ(GnuplotText("läufer_δ \xF0\x9F\x9A\xB6"), "läufer_δ \xF0\x9F\x9A\xB6");
  EXPECT_EQ(GnuplotText("\xff\xfe"), "??");
  EXPECT_EQ(GnuplotText("\xc3("), "?(");           // a lead byte without its continuation
  EXPECT_EQ(GnuplotText("\xc0\xaf"), "??");        // overlong '/'
  EXPECT_EQ(GnuplotText("\xed\xa0\x80"), "???");   // a UTF-16 surrogate
  EXPECT_EQ(GnuplotText("\xf4\x90\x80\x80"), "????");  // past U+10FFFF
  EXPECT_EQ(GnuplotText("x\xe2\x82"), "x??");      // cut short at the end
  EXPECT_EQ(GnuplotText("\x80"), "?");             // a stray continuation byte
}

TEST(HtmlText, TurnsMarkupIntoText) {
  EXPECT_EQ(HtmlText("<script>alert('x' & \"y\")</script>"),
            "&lt;script&gt;alert(&#39;x&#39; &amp; &quot;y&quot;)&lt;/script&gt;");
  EXPECT_EQ(HtmlText("läufer"), "läufer");
}

TEST(HtmlText, ReplacesInvalidUtf8WithTheReplacementCharacter) {
  EXPECT_EQ(HtmlText("r\xff\xc3("), "r\xEF\xBF\xBD\xEF\xBF\xBD(");
}

/// The steps figure's script for a synthetic run in a folder named `name`.
std::string StepsScript(const std::string& name, bool draw) {
  const fs::path root = fs::temp_directory_path() / ("pdw_escape_test_" + std::to_string(getpid()));
  const fs::path run_dir = root / name;
  const fs::path figures = root / "figures";
  fs::remove_all(root);
  WriteSyntheticRun(run_dir.string(), {});
  fs::create_directories(figures);
  const RunData run = LoadRun(run_dir.string());
  const Figure f = WriteStepsFigure(figures.string(), run, ComputeGenerationStats(run));
  if (draw) {
    RunGnuplot(figures.string(), {f});
    // The payloads below run `touch PWNED` in gnuplot's folder if any of them gets through.
    EXPECT_FALSE(fs::exists(figures / "PWNED")) << "a command in the run name ran";
  }
  std::ifstream in(figures / (f.stem + ".gp"));
  std::stringstream text;
  text << in.rdbuf();
  fs::remove_all(root);
  return text.str();
}

TEST(Figures, AHostileRunNameChangesNoLineOfTheScriptButItsText) {
  const std::string plain = StepsScript("plain_name_of_eighteen_", false);
  for (const std::string name : {"r\nsystem('touch PWNED')\n#", "r\n!touch PWNED\n", "r'\nsystem(\"touch PWNED\")\n'",
                                 "r\n`touch PWNED`", "r\\\n!touch PWNED", "r\xff\n@PWNED"}) {
    const std::string hostile = StepsScript(name, true);
    // The same lines as for a plain name: the name could not start a line of its own.
    EXPECT_EQ(std::count(hostile.begin(), hostile.end(), '\n'), std::count(plain.begin(), plain.end(), '\n')) << hostile;
    // The name shows only in the comment on top and inside the title's literal, which it cannot end.
    std::istringstream lines(hostile);
    int shown = 0;
    for (std::string line; std::getline(lines, line);) {
      if (line.find("PWNED") == std::string::npos) continue;
      ++shown;
      const bool comment = line.rfind("# ", 0) == 0;
      const bool title = line.rfind("set title '", 0) == 0 && line.back() == '\'' &&
                         std::count(line.begin(), line.end(), '\'') == 2;
      EXPECT_TRUE(comment || title) << line;
      EXPECT_EQ(line.find('`'), std::string::npos) << line;
    }
    EXPECT_EQ(shown, 2) << hostile;
  }
}

}  // namespace
}  // namespace pdw::reports
