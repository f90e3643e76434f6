// packsim report: a page that parses, embeds every image it shows, loads nothing, and names
// the run's numbers; screenshotted by headless Chromium where one is installed.
#include <cstdlib>
#include <filesystem>
#include <cctype>

#include <gtest/gtest.h>

#include "render/gnuplot.h"
#include "render/base64.h"
#include "render/image.h"
#include "support/test_support.h"

namespace packsim::render {
namespace {

using packsim::test::CommandResult;
using packsim::test::file_exists;
using packsim::test::read_text;
using packsim::test::run_packsim;
using packsim::test::TempDir;

TEST(Base64, RoundTripsEveryLength) {
  for (std::string s : {"", "a", "ab", "abc", "abcd", "\xff\x00\x10 binary"}) {
    EXPECT_EQ(base64_decode(base64_encode(s)), s);
  }
  EXPECT_EQ(base64_encode("Man"), "TWFu");
  EXPECT_EQ(base64_encode("Ma"), "TWE=");
  EXPECT_THROW(base64_decode("abc"), std::invalid_argument);
}

// Open and close tags nest (void elements excepted): the page parses as HTML without the
// error recovery browsers do silently. A hand scan: std::regex recurses per character and
// overflows the stack on 100 kB attributes.
std::string unbalanced_tag(const std::string& html) {
  std::vector<std::string> open;
  for (std::size_t at = html.find('<'); at != std::string::npos; at = html.find('<', at + 1)) {
    const bool closing = html.compare(at + 1, 1, "/") == 0;
    std::size_t name_start = at + 1 + closing, name_end = name_start;
    while (name_end < html.size() && std::isalnum(static_cast<unsigned char>(html[name_end]))) ++name_end;
    if (name_end == name_start) continue;  // <!DOCTYPE>, a '<' in text
    const std::string name = html.substr(name_start, name_end - name_start);
    if (name == "img" || name == "meta" || name == "br") continue;
    if (closing) {
      if (open.empty() || open.back() != name) return "</" + name + ">";
      open.pop_back();
    } else {
      open.push_back(name);
    }
  }
  return open.empty() ? "" : "<" + open.back() + "> never closed";
}

// The src attribute of every <img>.
std::vector<std::string> image_sources(const std::string& html) {
  std::vector<std::string> sources;
  for (std::size_t at = html.find("<img"); at != std::string::npos; at = html.find("<img", at + 1)) {
    const std::size_t src = html.find("src=\"", at);
    const std::size_t end = html.find('"', src + 5);
    sources.push_back(html.substr(src + 5, end - src - 5));
  }
  return sources;
}

struct SmallRun {
  TempDir dir;
  std::string path;
  SmallRun() {
    packsim::test::write_text(dir.file("s.toml"),
                              "seed = 4\n[container]\nkind = \"tetra1\"\nedge = 0.06\n"
                              "[particles]\ncount = 6\ndiameter = 0.005\n[feed]\ninterval = 0.3\n");
    path = dir.file("run");
    const CommandResult r = run_packsim("run " + dir.file("s.toml") + " --out " + path);
    if (r.exit_status != 0) throw std::runtime_error(r.output);
  }
};

TEST(ReportCommand, PageParsesEmbedsItsImagesAndNamesTheNumbers) {
  SmallRun run;
  const CommandResult r = run_packsim("report " + run.path);
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const std::string page = read_text(run.path + "/report.html");
  EXPECT_EQ(unbalanced_tag(page), "");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  // Nothing to fetch: no links, scripts or external sources.
  for (const char* s : {"http:", "https:", "<script", "<link", "url("}) EXPECT_EQ(page.find(s), std::string::npos) << s;
  // Every image is an embedded PNG that decodes.
  int images = 0;
  for (const std::string& src : image_sources(page)) {
    ASSERT_EQ(src.rfind("data:image/png;base64,", 0), 0u) << src.substr(0, 60);
    const std::string png = base64_decode(src.substr(22));
    EXPECT_EQ(png.substr(1, 3), "PNG");
    ++images;
  }
  EXPECT_GE(images, 4);  // renders
  if (!find_program("gnuplot").empty()) {
    // E_g, e(n) and the landscape: 6 spheres all touch a wall, so no FCC-height plot.
    EXPECT_GE(images, 7);
  }
  // The run's numbers and the paper's.
  EXPECT_NE(page.find("<td>6 of 6</td>"), std::string::npos);
  EXPECT_NE(page.find("settled"), std::string::npos);
  EXPECT_NE(page.find("0.740 &plusmn; 0.005"), std::string::npos);
  EXPECT_NE(page.find("kind = \"tetra1\""), std::string::npos);  // the scenario as run
}

TEST(ReportCommand, HeadlessChromiumShowsAPageThatIsNotBlank) {
  std::string browser;
  for (const char* name : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"}) {
    if (file_exists(name)) browser = name;
  }
  if (browser.empty()) GTEST_SKIP() << "no headless Chromium installed";
  SmallRun run;
  ASSERT_EQ(run_packsim("report " + run.path).exit_status, 0);
  const std::string shot = run.dir.file("shot.png");
  const std::string command = browser + " --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --window-size=1200,6000 --screenshot=" +
                              shot + " file://" + run.path + "/report.html > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const Image image = read_png(shot);
  int dark = 0, coloured = 0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    const int r = image.rgb[i], g = image.rgb[i + 1], b = image.rgb[i + 2];
    dark += r + g + b < 200;
    coloured += std::abs(r - g) > 30 || std::abs(g - b) > 30;
  }
  EXPECT_GT(dark, 2000);      // text
  EXPECT_GT(coloured, 2000);  // renders and plots (the window is tall enough to reach the plots)
}

TEST(ReportCommand, BadInputWritesNothing) {
  TempDir dir;
  const CommandResult none = run_packsim("report " + dir.file("nope"));
  EXPECT_EQ(none.exit_status, 2) << none.output;
  EXPECT_NE(none.output.find("expected a run directory"), std::string::npos) << none.output;
  SmallRun run;
  packsim::test::write_text(run.path + "/report.html", "keep");
  const CommandResult again = run_packsim("report " + run.path);
  EXPECT_EQ(again.exit_status, 2) << again.output;
  EXPECT_NE(again.output.find("exists; use --force"), std::string::npos) << again.output;
  EXPECT_EQ(read_text(run.path + "/report.html"), "keep");
}

}  // namespace
}  // namespace packsim::render
