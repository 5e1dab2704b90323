// Reports of every shipped scene: the folder's files, the page's references, the PNG sizes, the
// JSON (the same as `liftplan solve --json`), the CSV; and the atomic write on errors.
#include "planner/report/report.h"

#include <gtest/gtest.h>
#include <stb/stb_image.h>
#include <stdlib.h>  // mkdtemp
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "engine/compile/compiler.h"
#include "engine/io/format.h"
#include "planner/cli/cli.h"
#include "planner/output/output_files.h"
#include "planner/output/sha256.h"
#include "planner/report/report_data.h"
#include "planner/report/report_sections.h"
#include "planner/run/static_plan.h"
#include "render/png.h"
#include "render/renderer.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {
namespace fs = std::filesystem;

const std::string kScenes = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes";
const std::string kData = LIFTPLAN_TEST_DATA_DIR;

SceneModel Load(const std::string& path) {
  Diagnostics diag;
  std::optional<SceneModel> m = CompileScene(path, {}, diag);
  EXPECT_TRUE(m) << diag.Format();
  return m ? *m : SceneModel{};
}

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh temporary folder, removed with everything in it at the end of the test.
class TempFolder {
 public:
  TempFolder() {
    std::string t = (fs::temp_directory_path() / "liftplan_report_test.XXXXXX").string();
    if (mkdtemp(t.data()) != nullptr) path_ = t;
  }
  ~TempFolder() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Width and height from a PNG's IHDR chunk; false if it is not a PNG.
bool PngSize(const fs::path& p, int& w, int& h) {
  const std::string b = Read(p);
  if (b.size() < 24 || b.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return false;
  const auto be32 = [&](size_t at) {
    return (static_cast<unsigned char>(b[at]) << 24) |
           (static_cast<unsigned char>(b[at + 1]) << 16) |
           (static_cast<unsigned char>(b[at + 2]) << 8) | static_cast<unsigned char>(b[at + 3]);
  };
  w = static_cast<int>(be32(16));
  h = static_cast<int>(be32(20));
  return true;
}

// What follows the first `open` (an attribute inside a tag: from the end of that tag) up to
// the next `close`; empty when `open` is not there.
std::string Inner(const std::string& html, const std::string& open, const std::string& close) {
  size_t at = html.find(open);
  if (at == std::string::npos) return {};
  at = html.find('>', at);
  if (at == std::string::npos) return {};
  const size_t end = html.find(close, at + 1);
  return end == std::string::npos ? std::string() : html.substr(at + 1, end - at - 1);
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Every entry of a folder (names, recursively), for "left as it was" comparisons.
std::set<std::string> Listing(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out.insert(fs::relative(e.path(), dir).string() + (e.is_directory() ? "/" : ""));
  }
  return out;
}

class ReportScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ReportScene, FolderIsCompleteAndSelfContained) {
  const SceneModel model = Load(kScenes + "/" + GetParam());
  TempFolder tmp;
  ASSERT_FALSE(tmp.path().empty());
  const fs::path out = tmp.path() / "report";
  std::ostringstream progress, err;
  ASSERT_EQ(WriteReport(model, out.string(), progress, err), kExitOk) << err.str();
  EXPECT_EQ(err.str(), "");

  // One progress line per step, and a last line.
  const std::string p = progress.str();
  EXPECT_EQ(static_cast<size_t>(std::count(p.begin(), p.end(), '\n')), model.plan.size() + 1) << p;

  // Only the report folder was made, no temporary sibling left.
  EXPECT_EQ(Listing(tmp.path()).count("report/"), 1u);
  for (const auto& e : fs::directory_iterator(tmp.path())) {
    EXPECT_EQ(e.path().filename(), "report") << "left behind: " << e.path();
  }

  // The page and its references.
  const std::string html = Read(out / "index.html");
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http:"), std::string::npos);
  EXPECT_EQ(html.find("https:"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(html.find("url("), std::string::npos);
  const std::regex ref("(src|href)\\s*=\\s*\"([^\"]*)\"", std::regex::icase);
  std::set<std::string> referenced;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), ref); it != std::sregex_iterator();
       ++it) {
    const std::string target = (*it)[2].str();
    ASSERT_FALSE(target.empty());
    if (target[0] == '#') {  // a place in the page itself
      EXPECT_NE(html.find("id=\"" + target.substr(1) + "\""), std::string::npos) << target;
      continue;
    }
    EXPECT_EQ(target.find(':'), std::string::npos) << "not a relative file: " << target;
    EXPECT_NE(target[0], '/') << target;
    EXPECT_EQ(target.find(".."), std::string::npos) << target;
    const fs::path file = out / target;
    EXPECT_TRUE(fs::is_regular_file(file)) << "missing: " << target;
    referenced.insert(target);
  }
  EXPECT_TRUE(referenced.count("results.json"));
  EXPECT_TRUE(referenced.count("results.csv"));

  // Three PNGs per step, each shown on the page: the 1280x720 isometric view and the 960x540
  // side elevation and plan view, each with its dimension overlay.
  int pngs = 0, small = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().extension() != ".png") continue;
    ++pngs;
    int w = 0, h = 0;
    ASSERT_TRUE(PngSize(e.path(), w, h)) << e.path();
    const std::string stem = e.path().stem().string();
    const bool view = stem.size() > 5 && (stem.compare(stem.size() - 5, 5, "_side") == 0 ||
                                          stem.compare(stem.size() - 5, 5, "_plan") == 0);
    small += view ? 1 : 0;
    EXPECT_EQ(w, view ? 960 : 1280) << stem;
    EXPECT_EQ(h, view ? 540 : 720) << stem;
    EXPECT_TRUE(referenced.count(e.path().filename().string())) << e.path();
  }
  EXPECT_EQ(pngs, 3 * static_cast<int>(model.plan.size()));
  EXPECT_EQ(small, 2 * static_cast<int>(model.plan.size()));
  EXPECT_EQ(Count(html, "<svg class=\"overlay\""), 3 * model.plan.size());

  // The cover sheet: the scene file by its hash, a GO banner, the design basis and the tables.
  std::string sha;
  std::string why;
  ASSERT_TRUE(Sha256File(model.file, sha, why)) << why;
  EXPECT_EQ(Inner(html, "id=\"scene-sha256\"", "</td>"), "<code>" + sha + "</code>");
  EXPECT_EQ(Inner(html, "id=\"overrides\"", "</td>"), "none");
  EXPECT_EQ(Inner(html, "id=\"report-date\"", "</td>"), "not stated (--date or SOURCE_DATE_EPOCH)");
  EXPECT_EQ(Inner(html, "id=\"version\"", "</td>").rfind("liftplan 0.1.0", 0), 0u);
  EXPECT_EQ(Inner(html, "id=\"banner\" class=\"banner go\"", "</span>"),
            "<span class=\"verdict\">GO");
  EXPECT_NE(Inner(html, "id=\"design-basis\"", "</table>").find("Weight contingency"),
            std::string::npos);
  const std::string weights = Inner(html, "id=\"weights\"", "</table>");
  for (const Body& b : model.bodies) {
    if (b.role != BodyRole::kLoad) continue;
    EXPECT_NE(weights.find("<td>" + b.name + "</td><td>load</td><td class=\"num\">" +
                           FormatMass(b.mass) + "</td>"),
              std::string::npos)
        << b.name << " in " << weights;
  }
  EXPECT_FALSE(Inner(html, "id=\"hook-loads\"", "</table>").empty());
  double total = 0.0;
  for (const YAML::Node& step : YAML::Load(Read(out / "results.json"))["steps"]) {
    total += step["duration"].as<double>();
  }
  EXPECT_NE(
      Inner(html, "id=\"durations\"", "</table>")
          .find("<td><b>total</b></td><td class=\"num\"><b>" + FormatFixed(total, 1) + "</b></td>"),
      std::string::npos);
  EXPECT_FALSE(Inner(html, "id=\"actuators\"", "</table>").empty());
  for (const PlanStep& step : model.plan) {
    EXPECT_NE(html.find(step.name), std::string::npos) << step.name;
  }
  // Every step's checks are in the page: the shipped plans pass all of them.
  EXPECT_NE(html.find("pass</span>"), std::string::npos);
  EXPECT_EQ(html.find("FAIL</span>"), std::string::npos);
  EXPECT_NE(html.find("load_tilt"), std::string::npos);
  EXPECT_NE(html.find("Highest utilisation of each kind of limit check"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);

  // results.json is exactly what `liftplan solve --json` prints.
  std::ostringstream solve_out, solve_err;
  ASSERT_EQ(RunCli({"solve", kScenes + "/" + GetParam(), "--json"}, solve_out, solve_err), kExitOk)
      << solve_err.str();
  EXPECT_EQ(Read(out / "results.json"), solve_out.str());

  // results.csv: a header with units and one row per step, all with the same column count.
  const std::string csv = Read(out / "results.csv");
  std::istringstream lines(csv);
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(lines, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), model.plan.size() + 1);
  EXPECT_NE(rows[0].find(".tension [N]"), std::string::npos);
  EXPECT_NE(rows[0].find(".base.Fz [N]"), std::string::npos);
  EXPECT_NE(rows[0].find(".base.Mx [N*m]"), std::string::npos);
  const auto columns = [](const std::string& s) { return std::count(s.begin(), s.end(), ',') + 1; };
  for (const std::string& r : rows) EXPECT_EQ(columns(r), columns(rows[0])) << r;
}

INSTANTIATE_TEST_SUITE_P(ReportShipped, ReportScene,
                         ::testing::Values("e4_simple_crane.yaml", "fpso_crane.yaml",
                                           "knuckle_boom.yaml", "sheer_leg_platform.yaml",
                                           "tandem_heavy_lift.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return fs::path(info.param).stem().string();
                         });

TEST(ReportChecks, AFailedCheckIsShownHighlightedAndIsExit1) {
  const fs::path dir = fs::temp_directory_path() / "liftplan_report_failed_check";
  fs::remove_all(dir);
  std::ostringstream out, err;
  const int code =
      RunCli({"report", std::string(LIFTPLAN_TEST_DATA_DIR) + "/plan/plan_e4_slew_into_column.yaml",
              "--out", dir.string()},
             out, err);
  EXPECT_EQ(code, kExitCheckFailed) << err.str();
  EXPECT_NE(err.str().find("check failed: step 'slew-to-port': clearance payload"),
            std::string::npos)
      << err.str();
  std::ifstream in(dir / "index.html");
  std::stringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find("FAIL</span>"), std::string::npos);
  EXPECT_NE(html.str().find("clashes with neighbour.column"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ReportSweep, BaseReactionsAgainstTheSlewAngleInOneFolder) {
  const fs::path dir = fs::temp_directory_path() / "liftplan_sweep_report";
  fs::remove_all(dir);
  std::ostringstream out, err;
  ASSERT_EQ(RunCli({"sweep", kScenes + "/e4_simple_crane.yaml", "--vary",
                    "crane.slew=0deg:360deg:30deg", "--report", dir.string()},
                   out, err),
            kExitOk)
      << err.str();
  std::ifstream in(dir / "index.html");
  std::stringstream page;
  page << in.rdbuf();
  const std::string html = page.str();
  EXPECT_NE(html.find("Base reaction forces against crane.slew"), std::string::npos);
  EXPECT_NE(html.find("Base reaction moments against crane.slew"), std::string::npos);
  EXPECT_NE(html.find("crane.slew [deg]"), std::string::npos);  // the x axis, in degrees
  // Every file the page names is in the folder, and nothing else is needed.
  for (const char* ref : {"point_1.png", "point_7.png", "point_13.png", "results.json"}) {
    EXPECT_NE(html.find(ref), std::string::npos) << ref;
    EXPECT_TRUE(fs::exists(dir / ref)) << ref;
  }
  EXPECT_EQ(html.find("http"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ReportScenes, EveryShippedSceneIsListed) {
  // The parameter list above must name every scene in scenes/.
  std::set<std::string> shipped;
  for (const auto& e : fs::directory_iterator(kScenes)) {
    if (e.path().extension() == ".yaml") shipped.insert(e.path().filename().string());
  }
  EXPECT_EQ(shipped, (std::set<std::string>{
                         "e4_simple_crane.yaml", "fpso_boom_swing.yaml", "fpso_crane.yaml",
                         "fpso_lift_in_waves.yaml", "knuckle_boom.yaml", "sheer_leg_platform.yaml",
                         "spreader_yaw_tuggers.yaml", "tandem_heavy_lift.yaml"}));
}

// An earlier report folder (it holds the marker) with a file of its own.
fs::path MakeOldReport(const fs::path& dir) {
  const fs::path out = dir / "report";
  fs::create_directories(out);
  std::ofstream(out / kReportMarker) << kReportMarkerText << "\nversion 0.1.0\n";
  std::ofstream(out / "index.html") << "old report\n";
  return out;
}

TEST(ReportAtomic, NotConvergedLeavesTheOldFolderAndNoTemp) {
  const SceneModel model = Load(kData + "/statics/statics_unheld_until_attached.yaml");
  TempFolder tmp;
  const fs::path out = MakeOldReport(tmp.path());
  const std::set<std::string> before = Listing(tmp.path());
  std::ostringstream progress, err;
  EXPECT_EQ(WriteReport(model, out.string(), progress, err), kExitNotConverged);
  EXPECT_NE(err.str().find("before-slinging"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("nothing was written"), std::string::npos) << err.str();
  EXPECT_EQ(Listing(tmp.path()), before);
  EXPECT_EQ(Read(out / "index.html"), "old report\n");
}

TEST(ReportAtomic, RenderErrorMidwayLeavesTheOldFolderAndNoTemp) {
  // A scene whose mesh file exists (the compiler checks that) but is no mesh: the plan solves,
  // the temporary folder is made, and rendering the first step fails.
  TempFolder tmp;
  const fs::path scene_dir = tmp.path() / "scene";
  fs::create_directories(scene_dir);
  std::ofstream(scene_dir / "broken.obj") << "this is not a mesh\n";
  std::string yaml = Read(kScenes + "/e4_simple_crane.yaml");
  const std::string column = "../assets/e4_column.obj";
  ASSERT_NE(yaml.find(column), std::string::npos);
  yaml.replace(yaml.find(column), column.size(), "broken.obj");
  const std::string assets = std::string(LIFTPLAN_SOURCE_DIR) + "/assets/";
  for (size_t at = yaml.find("../assets/"); at != std::string::npos;
       at = yaml.find("../assets/", at)) {
    yaml.replace(at, 10, assets);
  }
  std::ofstream(scene_dir / "e4.yaml") << yaml;
  const SceneModel model = Load((scene_dir / "e4.yaml").string());
  ASSERT_FALSE(model.bodies.empty());

  const fs::path out = MakeOldReport(tmp.path());
  const std::set<std::string> before = Listing(tmp.path());
  std::ostringstream progress, err;
  EXPECT_EQ(WriteReport(model, out.string(), progress, err), kExitBadInput);
  EXPECT_NE(err.str().find("broken.obj"), std::string::npos) << err.str();
  EXPECT_EQ(Listing(tmp.path()), before);
  EXPECT_EQ(Read(out / "index.html"), "old report\n");
}

TEST(ReportAtomic, UnwritableOutputIsBadInputAndWritesNothing) {
  const SceneModel model = Load(kScenes + "/e4_simple_crane.yaml");
  TempFolder tmp;
  std::ofstream(tmp.path() / "a_file") << "x\n";
  const std::set<std::string> before = Listing(tmp.path());
  std::ostringstream progress, err;
  // The parent is a file, not a folder.
  EXPECT_EQ(WriteReport(model, (tmp.path() / "a_file" / "report").string(), progress, err),
            kExitBadInput);
  // The output path is a file.
  EXPECT_EQ(WriteReport(model, (tmp.path() / "a_file").string(), progress, err), kExitBadInput);
  EXPECT_EQ(Listing(tmp.path()), before);
  EXPECT_EQ(Read(tmp.path() / "a_file"), "x\n");
}

TEST(ReportAtomic, ReplacesAnOldReport) {
  const SceneModel model = Load(kScenes + "/e4_simple_crane.yaml");
  TempFolder tmp;
  const fs::path out = MakeOldReport(tmp.path());
  std::ofstream(out / "stale.txt") << "from before\n";
  std::ostringstream progress, err;
  ASSERT_EQ(WriteReport(model, out.string(), progress, err), kExitOk) << err.str();
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  EXPECT_NE(Read(out / "index.html"), "old report\n");
  EXPECT_EQ(Listing(tmp.path()).size(), Listing(out).size() + 1);  // just the folder itself
}

// `report --json` prints results.json on stdout once the folder is written; progress stays on
// stderr. Nothing is printed when nothing is written.
TEST(ReportJson, PrintsResultsJsonOnceTheFolderIsWritten) {
  TempFolder tmp;
  const fs::path out = tmp.path() / "report";
  const CliRun run =
      Cli({"report", kScenes + "/e4_simple_crane.yaml", "--out", out.string(), "--json"});
  ASSERT_EQ(run.code, kExitOk) << run.err;
  EXPECT_EQ(run.out, Read(out / "results.json"));
  EXPECT_NE(run.err.find("report: step 1/1 'lift'"), std::string::npos) << run.err;
  const YAML::Node json = YAML::Load(run.out);
  ASSERT_EQ(json["steps"].size(), 1u);
  EXPECT_EQ(json["steps"][0]["name"].as<std::string>(), "lift");
  EXPECT_TRUE(json["steps"][0]["converged"].as<bool>());
  EXPECT_TRUE(json["steps"][0]["hooks"]["crane.main_hook"]["position"].IsSequence());
  for (const YAML::Node& check : json["steps"][0]["checks"]) EXPECT_TRUE(check["ok"].as<bool>());

  const CliRun failed = Cli({"report", kData + "/statics/statics_unheld_until_attached.yaml",
                             "--out", (tmp.path() / "other").string(), "--json"});
  EXPECT_EQ(failed.code, kExitNotConverged);
  EXPECT_EQ(failed.out, "");
  EXPECT_FALSE(fs::exists(tmp.path() / "other"));
}

// A folder of someone else's files is refused before anything is solved or written.
TEST(ReportAtomic, AFolderThatIsNotAReportIsRefused) {
  const SceneModel model = Load(kScenes + "/e4_simple_crane.yaml");
  TempFolder tmp;
  const fs::path out = tmp.path() / "report";
  fs::create_directories(out);
  std::ofstream(out / "index.html") << "my own page\n";
  const std::set<std::string> before = Listing(tmp.path());
  std::ostringstream progress, err;
  EXPECT_EQ(WriteReport(model, out.string(), progress, err), kExitBadInput);
  EXPECT_EQ(err.str(), "liftplan: error: report: '" + out.string() +
                           "' holds files that are not a liftplan report ('index.html'); "
                           "expected a new folder name, an empty folder or an earlier report; "
                           "nothing was written\n");
  EXPECT_EQ(progress.str(), "");
  EXPECT_EQ(Listing(tmp.path()), before);
  EXPECT_EQ(Read(out / "index.html"), "my own page\n");
}

TEST(ReportCharts, SweepReactionsAgainstTheVariedValue) {
  const SceneModel model = Load(kScenes + "/e4_simple_crane.yaml");
  StaticPlan plan(model);
  ASSERT_TRUE(plan.Run(0).back().statics.converged);
  const int slew = model.FindController("crane.slew");
  std::vector<double> values;
  std::vector<StepResult> points;
  for (int deg = 0; deg <= 360; deg += 30) {
    values.push_back(deg * 3.14159265358979323846 / 180.0);
    points.push_back(plan.SolveWith({slew, values.back()}));
  }
  const std::string svg = SweepReactionCharts(model, slew, values, points);
  EXPECT_NE(svg.find("crane.slew [deg]"), std::string::npos);
  EXPECT_NE(svg.find("crane Mx"), std::string::npos);
  EXPECT_NE(svg.find(">360<"), std::string::npos);  // the x axis runs over the varied range
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '<') > 50, true);
}

size_t Occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// One load-chart plot per chart: the SWL curve and one point per step, labelled with the step's
// number; the tensions against time run over the whole plan, through every solved instant of
// every move, with each step's start marked.
TEST(ReportCharts, LoadChartsAndTensionsAlongThePlan) {
  const SceneModel model = Load(kScenes + "/knuckle_boom.yaml");
  StaticPlan plan(model);
  const std::vector<StepResult> steps = plan.Run(static_cast<int>(model.plan.size()) - 1);
  ASSERT_TRUE(steps.back().statics.converged);
  ASSERT_FALSE(model.load_charts.empty());
  const std::string plots = LoadChartPlots(model, steps);
  EXPECT_EQ(Occurrences(plots, "<svg"), model.load_charts.size());
  for (const LoadChart& chart : model.load_charts) {
    EXPECT_NE(plots.find("Load chart: " + model.bodies[chart.hook].name), std::string::npos);
  }
  // A curve, and a point (plus the legend's) for every step.
  EXPECT_EQ(Occurrences(plots, "<path"), model.load_charts.size());
  EXPECT_EQ(Occurrences(plots, "<circle"), model.load_charts.size() * (steps.size() + 1));
  for (size_t i = 0; i < steps.size(); ++i) {
    EXPECT_NE(plots.find(">" + std::to_string(i + 1) + "</text>"), std::string::npos) << i;
  }

  size_t instants = 0;
  double total = 0.0;
  for (size_t i = 0; i < steps.size(); ++i) {
    const StepResult& s = steps[i];
    total += s.duration;
    instants += s.path.size();
    if (!s.path.empty()) {
      EXPECT_EQ(s.path.front().time, 0.0);
      EXPECT_NEAR(s.path.back().time, s.duration - model.plan[i].wait, 1e-9);  // the move's end
      EXPECT_EQ(static_cast<int>(s.path.size()), s.move_instants + 1);         // with the start
    }
  }
  ASSERT_GT(instants, steps.size());
  const std::string time = PlanTensionTimeChart(model, steps);
  EXPECT_NE(time.find("time from the start of the plan [s]"), std::string::npos);
  for (size_t i = 1; i < steps.size(); ++i) {
    EXPECT_NE(time.find(">" + std::to_string(i + 1) + "</text>"), std::string::npos) << i;
  }
  EXPECT_EQ(Occurrences(time, "<circle"), 0u);  // lines only
  std::printf("[measured] knuckle boom: %zu solved instants over %.1f s\n", instants, total);
}

// SHA-256 against FIPS 180-4's examples and lengths around the padding boundaries (55, 56, 64,
// 119, 120 bytes; digests from an independent implementation).
TEST(ReportHash, Sha256OfKnownMessages) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_EQ(Sha256Hex(std::string(55, 'a')),
            "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(Sha256Hex(std::string(56, 'a')),
            "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(Sha256Hex(std::string(64, 'a')),
            "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
  EXPECT_EQ(Sha256Hex(std::string(119, 'a')),
            "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb");
  EXPECT_EQ(Sha256Hex(std::string(120, 'a')),
            "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c");
  std::string hex, error;
  EXPECT_FALSE(Sha256File("/nonexistent/scene.yaml", hex, error));
  EXPECT_EQ(error, "cannot read '/nonexistent/scene.yaml'");
}

TEST(ReportDate, FromTheOptionOrSourceDateEpochNeverTheClock) {
  std::string date, error;
  EXPECT_TRUE(ResolveReportDate("", nullptr, date, error));
  EXPECT_EQ(date, "");
  EXPECT_TRUE(ResolveReportDate("", "", date, error));
  EXPECT_EQ(date, "");
  EXPECT_TRUE(ResolveReportDate("", "0", date, error));
  EXPECT_EQ(date, "1970-01-01");
  EXPECT_TRUE(ResolveReportDate("", "1700000000", date, error));  // 2023-11-14 22:13:20 UTC
  EXPECT_EQ(date, "2023-11-14");
  EXPECT_TRUE(ResolveReportDate("", "951782400", date, error));  // 2000-02-29 00:00:00 UTC
  EXPECT_EQ(date, "2000-02-29");
  EXPECT_TRUE(ResolveReportDate("2024-02-29", "1700000000", date, error));  // the option wins
  EXPECT_EQ(date, "2024-02-29");
  EXPECT_FALSE(ResolveReportDate("2026-02-29", nullptr, date, error));
  EXPECT_EQ(error, "--date: expected a calendar date YYYY-MM-DD, found '2026-02-29'");
  EXPECT_FALSE(ResolveReportDate("15.12.2026", nullptr, date, error));
  EXPECT_FALSE(ResolveReportDate("", "-5", date, error));
  EXPECT_EQ(error, "SOURCE_DATE_EPOCH: expected seconds since 1970-01-01 UTC (digits), found '-5'");

  TempFolder tmp;
  const CliRun run = Cli({"report", kScenes + "/e4_simple_crane.yaml", "--out",
                          (tmp.path() / "r").string(), "--date", "2026-13-01"});
  EXPECT_EQ(run.code, kExitBadInput);
  EXPECT_EQ(run.err,
            "liftplan: error: report: --date: expected a calendar date YYYY-MM-DD, found "
            "'2026-13-01'\n");
  EXPECT_FALSE(fs::exists(tmp.path() / "r"));
}

// Our PNGs read back with stb_image (an independent decoder) and with DecodePng, pixel for
// pixel; the same image gives the same bytes.
TEST(ReportPng, EncodesLosslesslyAndReproducibly) {
  Image image;
  image.width = 301;
  image.height = 97;
  image.rgb.resize(3 * 301 * 97);
  uint32_t state = 12345;
  for (size_t i = 0; i < image.rgb.size(); ++i) {
    state = state * 1664525u + 1013904223u;
    // Flat runs and noise, as in a rendered frame.
    image.rgb[i] = (i / 3) % 301 < 150 ? static_cast<unsigned char>(40 + (i / 903) % 7)
                                       : static_cast<unsigned char>(state >> 24);
  }
  const std::vector<unsigned char> png = EncodePng(image);
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(EncodePng(image), png);
  int w = 0, h = 0, n = 0;
  unsigned char* pixels =
      stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &n, 3);
  ASSERT_NE(pixels, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, 301);
  EXPECT_EQ(h, 97);
  EXPECT_EQ(n, 3);
  EXPECT_TRUE(std::equal(image.rgb.begin(), image.rgb.end(), pixels));
  stbi_image_free(pixels);
  Image back;
  ASSERT_TRUE(DecodePng(png, back));
  EXPECT_EQ(back.width, 301);
  EXPECT_EQ(back.rgb, image.rgb);
  std::vector<unsigned char> broken = png;
  broken[broken.size() / 2] ^= 0x55;  // inside IDAT: its CRC no longer matches
  EXPECT_FALSE(DecodePng(broken, back));
  Image empty;
  EXPECT_TRUE(EncodePng(empty).empty());
  image.rgb.pop_back();
  EXPECT_TRUE(EncodePng(image).empty());
}

// The sheer-leg lift: every hook's statics load plus what the supports carry adds up to the
// net weight of the loads and the rigging, the tugger lines' down pull and the share of the
// crane ropes' weight that the statics lumps on the lift, at every step (the vertical force
// balance), and the weight table's static hook load is net x contingency +
// rigging, as the lift's DAF basis has it.
TEST(ReportTables, HookLoadsAddUpToTheWeights) {
  const SceneModel model = Load(kScenes + "/sheer_leg_platform.yaml");
  StaticPlan plan(model);
  const std::vector<StepResult> steps = plan.Run(static_cast<int>(model.plan.size()) - 1);
  ASSERT_EQ(steps.size(), model.plan.size());
  const std::vector<LiftWeights> table = WeightTable(model, steps.front().lifts);
  ASSERT_EQ(table.size(), 1u);
  const LiftWeights& lift = table[0];
  EXPECT_EQ(lift.hooks.size(), 4u);
  EXPECT_NEAR(lift.design_mass, steps.front().lifts[0].static_hook_load, 1e-6);
  double net = 0.0;
  for (const WeightItem& it : lift.items) net += it.kind == "load" ? it.mass : 0.0;
  EXPECT_DOUBLE_EQ(net, lift.net_mass);
  EXPECT_NEAR(lift.design_mass, net * model.checks.weight_contingency + lift.rigging_mass, 1e-6);
  const Eigen::Vector3d up = -GravityInVessel(model).normalized();
  bool lifted = false, tugged = false;
  for (const StepResult& step : steps) {
    double sum = 0.0;
    for (int h : lift.hooks) sum += StaticHookLoad(model, step.statics, h);
    double supported = 0.0;
    std::vector<int> bodies = lift.hooks;
    for (const WeightItem& it : lift.items) {
      const int b = model.FindBody(it.name);
      if (b < 0) continue;
      bodies.push_back(b);
      // The support planes push along the vessel's z axis, heeled and trimmed.
      supported += step.statics.support_reaction[b] / model.gravity * up.z();
    }
    const double tuggers = TuggerDownPull(model, step.statics, bodies);
    const double ropes = RopeWeightOn(model, step.statics, bodies);
    lifted = lifted || supported == 0.0;
    tugged = tugged || std::abs(tuggers) > 1.0;
    // Hanging: to 1e-4 of the weight. Resting on its supports the balance closes to 2e-4 (the
    // set-down step: 142 kg of 997 t on 901 t of support reaction, with a force residual of mN).
    const double tolerance = supported == 0.0 ? 1e-4 : 2e-4;
    EXPECT_NEAR(sum + supported - tuggers - ropes, lift.net_mass + lift.rigging_mass,
                tolerance * (lift.net_mass + lift.rigging_mass))
        << step.name << ": hooks " << sum << " kg, supports " << supported << " kg, tuggers "
        << tuggers << " kg, rope weight " << ropes << " kg, residual "
        << step.statics.force_residual << " N, tolerance " << step.statics.force_tolerance;
  }
  EXPECT_TRUE(lifted);
  EXPECT_TRUE(tugged);
}

// Sling angles from the geometry of the equilibrium: each sling's span at the load against the
// vertical, and the design tension with the lift's factors; the utilisation is its check's.
TEST(ReportTables, RiggingRowsFollowTheEquilibrium) {
  const SceneModel model = Load(kScenes + "/sheer_leg_platform.yaml");
  StaticPlan plan(model);
  const std::vector<StepResult> steps = plan.Run(static_cast<int>(model.plan.size()) - 1);
  const StepResult* hanging = nullptr;
  for (const StepResult& s : steps) {
    bool free = true;
    for (double r : s.statics.support_reaction) free = free && r == 0.0;
    if (free) hanging = &s;
  }
  ASSERT_NE(hanging, nullptr);
  const std::vector<RiggingRow> rows = RiggingTable(model, *hanging);
  ASSERT_FALSE(rows.empty());
  const LiftBasis& lift = hanging->lifts[0];
  const Eigen::Vector3d up = -GravityInVessel(model).normalized();
  for (const RiggingRow& r : rows) {
    const Rope& rope = model.ropes[r.rope];
    EXPECT_TRUE(r.has_load) << r.name;
    // The end of the sling on the load and the point before it on its path.
    const RopePoint& end = rope.path.back();
    const RopePoint& prev = rope.path[rope.path.size() - 2];
    ASSERT_EQ(end.kind, RopePoint::Kind::kThimble);
    const auto point = [&](const RopePoint& p) {
      const Body& b = model.bodies[p.body];
      return hanging->statics.poses[p.body].Apply(
          p.kind == RopePoint::Kind::kThimble ? b.vertices[p.index].p_B : b.sheaves[p.index].p_B);
    };
    if (prev.kind == RopePoint::Kind::kThimble) {
      const Eigen::Vector3d d = (point(prev) - point(end)).normalized();
      EXPECT_NEAR(r.angle_from_vertical, std::acos(std::abs(d.dot(up))), 1e-9) << r.name;
    }
    EXPECT_GT(r.angle_from_vertical, 0.0);
    EXPECT_LT(r.angle_from_vertical, 3.14159265358979323846 / 2);
    EXPECT_NEAR(r.design_tension, r.tension * lift.contingency_ratio * lift.daf * lift.skew,
                1e-6 * r.tension);
    ASSERT_FALSE(r.check.empty()) << r.name;
    for (const CheckResult& c : hanging->checks) {
      if (c.subject == r.name && c.kind == r.check) {
        EXPECT_DOUBLE_EQ(c.utilisation, r.utilisation);
      }
    }
  }
}

// The clearance line joins the two nearest points of the pair the check found: their distance
// is the check's (Bullet's GJK) to within the shapes' collision margin.
TEST(ReportViews, ClearanceLineJoinsTheNearestPoints) {
  for (const char* scene :
       {"e4_simple_crane.yaml", "sheer_leg_platform.yaml", "tandem_heavy_lift.yaml"}) {
    const SceneModel model = Load(kScenes + "/" + scene);
    StaticPlan plan(model);
    for (const StepResult& step : plan.Run(static_cast<int>(model.plan.size()) - 1)) {
      for (const ViewDimension& d : StepDimensions(model, step)) {
        if (d.kind != "clearance") continue;
        double nearest = 1e300;
        for (const CheckResult& c : step.checks) {
          if (c.kind == "clearance") nearest = std::min(nearest, c.value);
        }
        if (nearest > 0.0) {
          EXPECT_NEAR((d.a - d.b).norm(), nearest, 0.05) << scene << " " << step.name;
        }
      }
    }
  }
}

// The overlay projects with the camera the renderer frames each preset with: a marker drawn at
// a dimension's end in the isometric, side and plan views lands on the overlay's point.
TEST(ReportViews, OverlayPointsLandOnTheRenderedPoints) {
  const SceneModel model = Load(kScenes + "/e4_simple_crane.yaml");
  StaticPlan plan(model);
  const StepResult step = plan.Run(0).back();
  const std::vector<ViewDimension> dims = StepDimensions(model, step);
  ASSERT_FALSE(dims.empty());
  const ViewDimension& radius = dims[0];
  EXPECT_EQ(radius.kind, "radius");
  Renderer renderer(model);
  const RenderState state = MakeRenderState(model, step.statics, "test");
  for (CameraPreset preset : {CameraPreset::kIsometric, CameraPreset::kSide, CameraPreset::kPlan}) {
    RenderOptions o;
    o.width = 480;
    o.height = 270;
    o.preset = preset;
    o.labels = false;
    o.shadows = false;
    o.markers = {radius.b};  // drawn with the preset's own framing (fixed_camera false)
    const Camera camera = renderer.AutoCamera(state, o);
    Image image;
    std::string error;
    ASSERT_TRUE(renderer.Render(state, o, image, error)) << error;
    const std::string svg = OverlaySvg({radius}, camera, renderer.WorldFromVessel(), 480, 270);
    ASSERT_NE(svg.find("data-b=\""), std::string::npos) << svg;
    const size_t at = svg.find("data-b=\"") + 8;
    const double x = std::stod(svg.substr(at));
    const double y = std::stod(svg.substr(svg.find(',', at) + 1));
    double sx = 0.0, sy = 0.0;
    int n = 0;
    for (int j = 0; j < image.height; ++j) {
      for (int i = 0; i < image.width; ++i) {
        const unsigned char* p = image.At(i, j);
        if (p[0] == kMarkerColour.r && p[1] == kMarkerColour.g && p[2] == kMarkerColour.b) {
          sx += i + 0.5;
          sy += j + 0.5;
          ++n;
        }
      }
    }
    ASSERT_GT(n, 0) << CameraPresetName(preset);
    EXPECT_NEAR(sx / n, x, 1.5) << CameraPresetName(preset);
    EXPECT_NEAR(sy / n, y, 1.5) << CameraPresetName(preset);
  }
}

// The failing plan: a NO-GO banner that names the failed clearance, its step and instant; the
// overrides and the date on the cover sheet; the same inputs give the same bytes.
TEST(ReportCover, NoGoBannerOverridesDateAndSameBytes) {
  TempFolder tmp;
  const std::string scene = kData + "/plan/plan_e4_slew_into_column.yaml";
  const std::vector<std::string> args = {"report",     scene,   "--date",
                                         "2026-12-15", "--set", "vessel.heel=0.5deg"};
  std::vector<std::string> a1 = args, a2 = args;
  a1.insert(a1.end(), {"--out", (tmp.path() / "one").string()});
  a2.insert(a2.end(), {"--out", (tmp.path() / "two").string()});
  const CliRun one = Cli(a1);
  ASSERT_EQ(one.code, kExitCheckFailed) << one.err;
  ASSERT_EQ(Cli(a2).code, kExitCheckFailed);
  const std::string html = Read(tmp.path() / "one" / "index.html");
  const std::string banner = Inner(html, "id=\"banner\" class=\"banner nogo\"", "</div>");
  EXPECT_EQ(banner.rfind("<span class=\"verdict\">NO-GO</span> failed check clearance of payload: "
                         "clashes with neighbour.column",
                         0),
            0u)
      << banner;
  EXPECT_NE(banner.find("'slew-to-port'"), std::string::npos) << banner;
  EXPECT_EQ(Inner(html, "id=\"overrides\"", "</td>"), "<code>vessel.heel=0.5deg</code>");
  EXPECT_EQ(Inner(html, "id=\"report-date\"", "</td>"), "2026-12-15");
  // Every input by its content: the included scene and each drawing mesh, once each.
  const std::string inputs = Inner(html, "id=\"input-files\"", "</td>");
  std::string sha, error;
  const std::string include =
      (fs::path(kData) / "../../scenes/e4_simple_crane.yaml").lexically_normal().string();
  ASSERT_TRUE(Sha256File(include, sha, error)) << error;
  EXPECT_NE(inputs.find("include " + include + ": <code>" + sha + "</code>"), std::string::npos)
      << inputs;
  const SceneModel model = Load(scene);
  ASSERT_EQ(model.scene_files.size(), 2u);
  EXPECT_EQ(model.scene_files[1], include);
  for (const std::string& mesh :
       {model.vessel.mesh, model.bodies[model.FindBody("crane.jib")].mesh}) {
    ASSERT_TRUE(Sha256File(mesh, sha, error)) << error;
    EXPECT_EQ(Occurrences(inputs, "mesh " + mesh + ": <code>" + sha + "</code>"), 1u) << inputs;
  }
  // Both bodies of the failed clearance are marked in the overlay.
  EXPECT_NE(html.find("class=\"dim clearance failed\""), std::string::npos);
  for (const auto& e : fs::directory_iterator(tmp.path() / "one")) {
    if (!e.is_regular_file()) continue;
    EXPECT_EQ(Read(e.path()), Read(tmp.path() / "two" / e.path().filename()))
        << e.path().filename();
  }
}

}  // namespace
}  // namespace liftplan
