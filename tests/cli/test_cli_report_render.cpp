// The report of `quell run` in a real browser (issue 9): Debian's Chromium, headless, renders
// OUT/report.html to a PNG and dumps the DOM after a small checking script (inserted into a copy
// of the page, so the report itself stays script-free) has measured every inline SVG figure and
// counted broken images and script errors. No network: the page is opened from a file and
// references nothing outside itself.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli_fixture.hpp"

namespace quell {
namespace {

constexpr int kWidth = 1000, kHeight = 3000;  // px, the browser window of the screenshot
// A blank page of kWidth × kHeight renders to a 15 KB PNG (Chromium 156, measured); a page with
// the report's tables and figures is hundreds of KB. Five times blank separates the two.
constexpr std::uintmax_t kBlankPngBytes = 15'000;

// Records script errors from the start, and on load writes the figure count, how many have a
// non-zero rendered box and drawn content (the bounding box of what the SVG draws: an empty or
// unparsed SVG still gets a default 300 × 150 box), the broken images and the errors into
// <pre id="render-check">.
constexpr const char* kCheckScript = R"(<script>
window.renderErrors = 0;
window.addEventListener('error', () => { window.renderErrors += 1; });
window.addEventListener('load', () => {
  const svgs = [...document.querySelectorAll('figure svg')];
  const rendered = svgs.filter(s => { const r = s.getBoundingClientRect(), b = s.getBBox();
                                      return r.width > 0 && r.height > 0 &&
                                             b.width > 0 && b.height > 0; });
  const broken = [...document.images].filter(i => !i.complete || i.naturalWidth === 0);
  const p = document.createElement('pre');
  p.id = 'render-check';
  p.textContent = `figures=${svgs.length} rendered=${rendered.length} ` +
                  `broken=${broken.length} errors=${window.renderErrors}`;
  document.body.appendChild(p);
});
</script>)";

bool chromium_installed() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Runs a shell command and returns its stdout.
std::string output_of(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  pclose(pipe);
  return out;
}

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t k = 0; k < 4; ++k)
    value = (value << 8) | static_cast<unsigned char>(bytes[at + k]);
  return value;
}

// Oracle: the browser's own layout (every figure has a non-zero rendered box, no broken image, no
// script error) and its screenshot (a PNG of the window's size, far from a blank page's size).
TEST_F(CliTest, ReportRendersInChromium) {
  if (!chromium_installed())
    GTEST_SKIP() << "chromium is not installed (Debian package chromium; "
                    "scripts/install-deps.sh installs it)";
  const CliResult run = quell("run '" + kSource + "/examples/five_dof/case.yaml' -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream results_file(dir_ / "out" / "results.json");
  const std::size_t figures = nlohmann::json::parse(results_file)["figures"].size();
  ASSERT_GE(figures, 8u);
  std::string page = read_file(dir_ / "out" / "report.html");
  const std::size_t head = page.find("<head>");
  ASSERT_NE(head, std::string::npos);
  page.insert(head + 6, kCheckScript);
  file("check.html", page);
  const fs::path png = dir_ / "report.png";
  const std::string dom = output_of(
      "timeout 60 chromium --headless --no-sandbox --disable-gpu --no-first-run "
      "--user-data-dir='" +
      (dir_ / "profile").string() + "' --window-size=" + std::to_string(kWidth) + "," +
      std::to_string(kHeight) + " --screenshot='" + png.string() + "' --dump-dom 'file://" +
      (dir_ / "check.html").string() + "' 2>/dev/null");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      dom, m, std::regex(R"(figures=(\d+) rendered=(\d+) broken=(\d+) errors=(\d+))")))
      << "the checking script did not run; chromium printed " << dom.size() << " bytes";
  EXPECT_EQ(std::stoul(m[1]), figures);
  EXPECT_EQ(std::stoul(m[2]), figures);
  EXPECT_EQ(std::stoul(m[3]), 0u);
  EXPECT_EQ(std::stoul(m[4]), 0u);
  ASSERT_TRUE(fs::exists(png));
  const std::string bytes = read_file(png);
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(big_endian(bytes, 16), std::uint32_t(kWidth));  // IHDR width, height
  EXPECT_EQ(big_endian(bytes, 20), std::uint32_t(kHeight));
  EXPECT_GT(fs::file_size(png), 5 * kBlankPngBytes);
}

}  // namespace
}  // namespace quell
