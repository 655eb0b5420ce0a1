// `testbed report` through the real program on small configurations (docs/report.md).
//  - every check the small configuration asks for ran (and nothing else), every image the page
//    embeds decodes (stb, through fw::scene::decodeImage), results.json's counts match the page's
//    banner and its cards, the page makes no request (a strict CSP, no http(s) URL) and fits its budget;
//  - headless Chromium: the page's #selftest drives the tabs, the slider, blink, the zoom and the
//    inspector with synthetic events and passes, the console stays silent; with JavaScript off the
//    same cards and images are there;
//  - a scene whose reference is skewed (TESTBED_REPORT_SKEW_REFERENCE) and a plug-in wrong on purpose
//    make it exit 1, with the failures listed at the top of the page;
//  - --baseline against an edited results.json lists exactly the edits;
//  - a tight --budget-mb stores the passing images smaller and the page fits it.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fw/scene/image_file.hpp"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

/// What a shell command printed and its exit status.
struct Shell {
  int status = -1;
  std::string out;
};

Shell shell(const std::string& command) {
  Shell run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The report of a small configuration into WORK_DIR/<name>; `extra` adds options or an environment.
Shell report(const std::string& name, const std::string& options, const std::string& environment = "") {
  const fs::path out = fs::path(WORK_DIR) / name;
  fs::remove_all(out);
  fs::create_directories(WORK_DIR);
  return shell(environment + " " TESTBED_PROGRAM " report --out " + out.string() + " " + options + " 2>" +
               (fs::path(WORK_DIR) / (name + ".stderr")).string());
}

/// One scene, two modes, two views, tiny images; few cases, a small BVH scene; the samples.
const std::string kSmall = "--sections render,collide,bvh,samples --scene " SOURCE_DIR
                           "/scenes/shapes.json --modes forward,deferred --views composite,normal --width 64 "
                           "--height 48 --cases 300 --objects 200 --rays 300";

/// RFC 4648 base64 decoding (the test's own, independent of the report's encoder).
std::vector<std::uint8_t> unbase64(const std::string& text) {
  std::vector<std::uint8_t> out;
  std::uint32_t bits = 0;
  int count = 0;
  for (const char c : text) {
    int v = -1;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    if (c >= '0' && c <= '9') v = c - '0' + 52;
    if (c == '+') v = 62;
    if (c == '/') v = 63;
    if (v < 0) continue;
    bits = (bits << 6) | static_cast<std::uint32_t>(v);
    if ((count += 6) >= 8) out.push_back(static_cast<std::uint8_t>(bits >> (count -= 8)));
  }
  return out;
}

/// Every value of attribute `name` in `html`.
std::vector<std::string> attributes(const std::string& html, const std::string& name) {
  // A plain search: std::regex recurses per character and overflows the stack on a long data URI.
  std::vector<std::string> out;
  const std::string key = " " + name + "=\"";
  for (std::size_t at = html.find(key); at != std::string::npos; at = html.find(key, at)) {
    at += key.size();
    const std::size_t end = html.find('"', at);
    if (end == std::string::npos) break;
    out.push_back(html.substr(at, end - at));
  }
  return out;
}

/// check id -> status of every check of results.json.
std::map<std::string, std::string> checks(const Json& doc) {
  std::map<std::string, std::string> out;
  for (const Json& s : doc["sections"])
    for (const Json& c : s["checks"]) out[c["id"]] = c["status"];
  return out;
}

TEST(Report, SmallConfigurationRunsWhatItListsAndEveryImageDecodes) {
  const Shell run = report("small", kSmall);
  ASSERT_EQ(run.status, 0) << run.out;
  const fs::path dir = fs::path(WORK_DIR) / "small";
  const Json doc = Json::parse(readText(dir / "results.json"));
  const std::string html = readText(dir / "index.html");
  EXPECT_TRUE(doc["finished"].get<bool>());
  // The render checks are exactly scene x mode x view of the configuration.
  std::set<std::string> render;
  for (const auto& [id, status] : checks(doc)) {
    EXPECT_TRUE(status == "pass" || status == "known") << id << " " << status;  // ran (not skipped), passed
    if (id.starts_with("render/")) render.insert(id);
  }
  const std::set<std::string> expected = {"render/shapes/forward/composite", "render/shapes/forward/normal",
                                          "render/shapes/deferred/composite", "render/shapes/deferred/normal"};
  EXPECT_EQ(render, expected);
  std::set<std::string> sections;
  for (const Json& s : doc["sections"]) sections.insert(s["id"]);
  EXPECT_EQ(sections, (std::set<std::string>{"render", "collide", "bvh", "samples"}));
  EXPECT_TRUE(checks(doc).count("collide/robust") && checks(doc).count("collide/legacy") &&
              checks(doc).count("bvh/pairs-and-rays"));

  // The page shows every check of results.json once, and its banner counts what results.json counts.
  const std::vector<std::string> cards = attributes(html, "data-check");
  EXPECT_EQ(std::set<std::string>(cards.begin(), cards.end()).size(), cards.size());
  EXPECT_EQ(cards.size(), checks(doc).size());
  for (const auto& [id, status] : checks(doc))
    EXPECT_NE(html.find("data-check=\"" + id + "\" data-status=\"" + status + "\""), std::string::npos) << id;
  EXPECT_EQ(attributes(html, "data-pass").at(0), std::to_string(doc["counts"]["pass"].get<int>()));
  EXPECT_EQ(attributes(html, "data-fail").at(0), std::to_string(doc["counts"]["fail"].get<int>()));
  EXPECT_EQ(attributes(html, "data-verdict").at(0), "PASS");

  // Every embedded image decodes; the render cards carry reference, Vulkan and heat map.
  std::size_t images = 0;
  for (const std::string& src : attributes(html, "src")) {
    ASSERT_TRUE(src.starts_with("data:image/png;base64,")) << src.substr(0, 60);
    const fw::scene::DecodedImage image = fw::scene::decodeImage(unbase64(src.substr(22)));
    EXPECT_TRUE(image.failure.empty()) << image.failure;
    EXPECT_GT(image.width * image.height, 0u);
    ++images;
  }
  EXPECT_GE(images, render.size() * 3);
  // No request leaves the page: a strict CSP, and no URL of any network scheme in it.
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_LT(html.size(), 20u * 1024 * 1024);
}

TEST(Report, PageWorksInHeadlessChromiumWithAndWithoutJavaScript) {
  ASSERT_EQ(report("chromium", kSmall).status, 0);
  const std::string url = "file://" + (fs::path(WORK_DIR) / "chromium" / "index.html").string();
  const std::string chromium = "chromium --headless --no-sandbox --disable-gpu --virtual-time-budget=10000 ";
  ASSERT_EQ(shell("command -v chromium >/dev/null").status, 0)
      << "chromium is missing: scripts/install-deps.sh installs it";
  const fs::path log = fs::path(WORK_DIR) / "chromium.console";
  const Shell dom =
      shell(chromium + "--enable-logging=stderr --v=0 --dump-dom '" + url + "#selftest' 2>" + log.string());
  ASSERT_EQ(dom.status, 0);
  const std::vector<std::string> selftest = attributes(dom.out, "data-selftest");
  ASSERT_EQ(selftest.size(), 1u) << "the self-test did not run";
  EXPECT_EQ(selftest[0], "PASS");
  // Any console message (an error, a CSP refusal) is a failure: the page logs nothing.
  const std::string console = readText(log);
  EXPECT_EQ(console.find(":CONSOLE"), std::string::npos) << console;
  // Without JavaScript every card and image is still there: the page with its script removed shows
  // the same cards and images (the viewers' tabs are the script's; the images are the markup's).
  const std::string html = readText(fs::path(WORK_DIR) / "chromium" / "index.html");
  const std::size_t script = html.find("<script>"), end = html.find("</script>");
  ASSERT_TRUE(script != std::string::npos && end != std::string::npos);
  const fs::path bare = fs::path(WORK_DIR) / "chromium" / "no-script.html";
  std::ofstream(bare) << html.substr(0, script) + html.substr(end + 9);
  const Shell off = shell(chromium + "--dump-dom 'file://" + bare.string() + "#selftest' 2>/dev/null");
  EXPECT_EQ(attributes(off.out, "data-check").size(), attributes(html, "data-check").size());
  EXPECT_EQ(attributes(off.out, "src").size(), attributes(html, "src").size());
  EXPECT_EQ(off.out.find("class=\"tabs\""), std::string::npos);
  EXPECT_TRUE(attributes(off.out, "data-selftest").empty());
}

TEST(Report, SkewedReferenceAndWrongPluginFailWithTheFailuresOnTop) {
  const Shell run = report("broken",
                           "--sections render,collide --scene " SOURCE_DIR
                           "/scenes/shapes.json --modes forward --views composite,normal --width 64 --height 48 "
                           "--cases 200 --impl plugin:" WRONG_PLUGIN,
                           "TESTBED_REPORT_SKEW_REFERENCE=shapes");
  EXPECT_EQ(run.status, 1) << run.out;
  const fs::path dir = fs::path(WORK_DIR) / "broken";
  const auto status = checks(Json::parse(readText(dir / "results.json")));
  EXPECT_EQ(status.at("render/shapes/forward/composite"), "fail");  // the darkened colours show in the lit frame
  EXPECT_EQ(status.at("render/shapes/forward/normal"), "pass");     // the normals do not depend on them
  EXPECT_EQ(status.at("collide/plugin:always-collides"), "fail");
  EXPECT_EQ(status.at("collide/robust"), "pass");
  const std::string html = readText(dir / "index.html");
  const std::size_t failures = html.find("id=\"failures\""), first = html.find("class=\"section\"");
  ASSERT_NE(failures, std::string::npos);
  EXPECT_LT(failures, first);
  const std::string top = html.substr(failures, first - failures);
  EXPECT_NE(top.find("render/shapes/forward/composite"), std::string::npos);
  EXPECT_NE(top.find("collide/plugin:always-collides"), std::string::npos);
  EXPECT_EQ(top.find("render/shapes/forward/normal"), std::string::npos);
  EXPECT_EQ(attributes(html, "data-verdict").at(0), "FAIL");
}

TEST(Report, BaselineListsExactlyTheEditedDifferences) {
  const std::string options = "--sections render --scene " SOURCE_DIR
                              "/scenes/shapes.json --modes forward,deferred --views composite,normal --width 48 "
                              "--height 32";
  const std::string skew = "TESTBED_REPORT_SKEW_REFERENCE=shapes";
  ASSERT_EQ(report("baseline-old", options, skew).status, 1);
  Json old = Json::parse(readText(fs::path(WORK_DIR) / "baseline-old" / "results.json"));
  Json& list = old["sections"][0]["checks"];
  // Edits: a failing check passed before (a regression), a passing one failed before (a fix), one
  // check was not there (new), and one is there no more (removed).
  std::set<std::string> edited;
  for (Json& c : list) {
    if (c["id"] == "render/shapes/deferred/composite") c["status"] = "pass";
    if (c["id"] == "render/shapes/forward/normal") c["status"] = "fail";
  }
  Json removed = list.back();
  const std::string gone = "render/shapes/forward/ghost";
  removed["id"] = gone;
  const std::string added = list[0]["id"];
  list.erase(list.begin());
  list.push_back(removed);
  const fs::path file = fs::path(WORK_DIR) / "baseline-edited.json";
  std::ofstream(file) << old.dump(1);
  ASSERT_EQ(report("baseline-new", options + " --baseline " + file.string(), skew).status, 1);
  const Json diff = Json::parse(readText(fs::path(WORK_DIR) / "baseline-new" / "results.json"))["baseline"];
  EXPECT_EQ(diff["regressions"], Json::array({"render/shapes/deferred/composite"}));
  EXPECT_EQ(diff["fixes"], Json::array({"render/shapes/forward/normal"}));
  EXPECT_EQ(diff["new"], Json::array({added}));
  EXPECT_EQ(diff["removed"], Json::array({gone}));
  const std::string html = readText(fs::path(WORK_DIR) / "baseline-new" / "index.html");
  EXPECT_NE(html.find("<ul data-diff=\"regressions\"><li>render/shapes/deferred/composite</li></ul>"),
            std::string::npos);
  EXPECT_NE(html.find("<ul data-diff=\"removed\"><li>" + gone + "</li></ul>"), std::string::npos);
}

TEST(Report, PassingImagesShrinkToKeepThePageUnderItsBudget) {
  const std::string options = "--sections render --scene " SOURCE_DIR "/scenes/shapes.json --width 333 --height 217";
  ASSERT_EQ(report("budget-wide", options).status, 0);
  ASSERT_EQ(report("budget-tight", options + " --budget-mb 1").status, 0);
  const std::string wide = readText(fs::path(WORK_DIR) / "budget-wide" / "index.html");
  const std::string tight = readText(fs::path(WORK_DIR) / "budget-tight" / "index.html");
  ASSERT_GT(wide.size(), 1024u * 1024) << "the configuration must overflow the tight budget to test it";
  EXPECT_LE(tight.size(), 1024u * 1024);
  // The same checks, each image still there, stored smaller (data-scale: the factor).
  EXPECT_EQ(attributes(tight, "data-check"), attributes(wide, "data-check"));
  EXPECT_EQ(attributes(tight, "src").size(), attributes(wide, "src").size());
  for (const std::string& scale : attributes(tight, "data-scale")) EXPECT_GE(std::stoi(scale), 4);
}

TEST(Report, BadInputIsExitTwo) {
  EXPECT_EQ(report("bad", "--sections render --scene /nonexistent.json").status, 2);
  EXPECT_EQ(report("bad", "--sections nothing").status, 2);
  EXPECT_EQ(report("bad", "--sections render --baseline /nonexistent.json").status, 2);
  EXPECT_EQ(report("bad", "--sections collide --impl plugin:/nonexistent.so").status, 2);
}

}  // namespace
