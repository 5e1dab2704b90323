// Reports of every shipped scene: the folder's files, the page's references, the PNG sizes, the
// JSON (the same as `liftplan solve --json`), the CSV; and the atomic write on errors.
#include "planner/report.h"

#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "engine/compile/compiler.h"
#include "planner/cli.h"
#include "planner/output_files.h"
#include "planner/static_plan.h"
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

  // One 1280x720 PNG per step, each shown on the page.
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().extension() != ".png") continue;
    ++pngs;
    int w = 0, h = 0;
    ASSERT_TRUE(PngSize(e.path(), w, h)) << e.path();
    EXPECT_EQ(w, 1280);
    EXPECT_EQ(h, 720);
    EXPECT_TRUE(referenced.count(e.path().filename().string())) << e.path();
  }
  EXPECT_EQ(pngs, static_cast<int>(model.plan.size()));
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
      RunCli({"report", std::string(LIFTPLAN_TEST_DATA_DIR) + "/plan_e4_slew_into_column.yaml",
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
  EXPECT_EQ(shipped,
            (std::set<std::string>{"e4_simple_crane.yaml", "fpso_crane.yaml", "knuckle_boom.yaml",
                                   "sheer_leg_platform.yaml", "spreader_yaw_tuggers.yaml",
                                   "tandem_heavy_lift.yaml"}));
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
  const SceneModel model = Load(kData + "/statics_unheld_until_attached.yaml");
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

  const CliRun failed = Cli({"report", kData + "/statics_unheld_until_attached.yaml", "--out",
                             (tmp.path() / "other").string(), "--json"});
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

}  // namespace
}  // namespace liftplan
