// The malformed-scene corpus: every tests/data/malformed/malformed_*.yaml must make `liftplan
// check` fail with exit code 2, print nothing on stdout, and report on stderr exactly one error,
// FILE:LINE:COLUMN: error: MESSAGE, at the place where the mistake was written.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "planner/cli.h"

namespace liftplan {
namespace {

namespace fs = std::filesystem;

const std::string kDataDir = std::string(LIFTPLAN_TEST_DATA_DIR) + "/malformed";

struct MalformedCase {
  const char* scene;    // file name under tests/data/malformed
  const char* at_file;  // file the error points into when not the scene (an include, a CSV)
  int line;
  int column;
  const char* message;  // a part of the message; @DATA@ stands for tests/data/malformed
};

void PrintTo(const MalformedCase& c, std::ostream* os) { *os << c.scene; }

const MalformedCase kCases[] = {
    {"malformed_bad_yaml.yaml", "", 9, 11,
     "invalid YAML: expected ']' to close the list opened here"},
    {"malformed_controller_actuator_named_twice.yaml", "", 6, 53,
     "controller 'hook_height': actuators[2]: 'hoist_ps' is named twice; name each actuator "
     "once"},
    {"malformed_controller_actuators_of_two_kinds.yaml", "", 6, 52,
     "controller 'both': actuators[1]: expected actuators of one kind, which move together; "
     "'crane.hoist_ps' is a winch, 'crane.luff_drive' a joint drive"},
    {"malformed_controller_tugger_not_yaw.yaml", "", 6, 29,
     "controller 'hook_height': tugger: only a spreader_yaw controller drives tugger winches; "
     "remove it"},
    {"malformed_controller_wrong_actuator_kind.yaml", "", 42, 42,
     "controller 'slew': expected one slewing gear or joint drive to drive, "
     "'crane.hoist_winch' is a winch"},
    {"malformed_dangling_attach_rope.yaml", "", 61, 14,
     "attach[0]: unknown rope, sling or tugger 'sling_b'; did you mean 'sling_a'?"},
    {"malformed_dangling_joint_actuator.yaml", "", 18, 21,
     "unknown actuator 'slew_gaer'; did you mean 'slew_gear'?"},
    {"malformed_dangling_parent.yaml", "", 16, 17,
     "parent: unknown body 'colum'; did you mean 'column'?"},
    {"malformed_dangling_set_controller.yaml", "", 53, 11,
     "set: unknown controller 'crane.slw'; did you mean 'crane.slew'?"},
    {"malformed_dangling_sheave.yaml", "", 38, 22,
     "path[1]: sheave: crane.jib has no sheave 'tipp'; did you mean 'tip'?"},
    {"malformed_dangling_thimble.yaml", "", 39, 23,
     "path[2]: thimble: crane.hook has no vertex 'eyes'; did you mean 'eye'?"},
    {"malformed_dangling_vertex.yaml", "", 17, 13,
     "at: crane.column has no vertex 'topp'; did you mean 'top'?"},
    {"malformed_dangling_winch.yaml", "", 37, 21,
     "path[0]: winch: unknown actuator 'hoist_wnch'; did you mean 'hoist_winch'?"},
    {"malformed_duplicate_key.yaml", "", 29, 9, "duplicate key 'mass' (first given at line 28)"},
    {"malformed_empty_file.yaml", "", 1, 1, "found an empty file"},
    {"malformed_heel_beyond_30.yaml", "", 5, 9,
     "heel: expected an angle within +/-30 deg, got '35 deg'"},
    {"malformed_include_cycle.yaml", "include_cycle_b.yaml", 4, 10,
     "include cycle: '@DATA@/include_cycle_a.yaml' is already being read "
     "(include_cycle_a.yaml -> include_cycle_b.yaml -> include_cycle_a.yaml)"},
    {"malformed_include_dangling.yaml", "include_crane_dangling.yaml", 10, 15,
     "parent: unknown body 'colum'; did you mean 'column'?"},
    {"malformed_include_missing.yaml", "", 8, 12,
     "include: cannot read scene file '@DATA@/include_no_such_file.yaml': no such file"},
    {"malformed_inertia_not_positive_definite.yaml", "", 13, 18,
     "inertia: expected a positive-definite inertia tensor, got principal moments -100000,"},
    {"malformed_inertia_triangle.yaml", "", 29, 18,
     "inertia: expected principal moments that a real body can have (each at most the sum of "
     "the other two), got 1000, 1000, 5000"},
    {"malformed_load_chart_decreasing_radius.yaml", "", 46, 29,
     "radius: expected values that increase along the list, got '15 m' after '20 m'"},
    {"malformed_load_chart_short_swl.yaml", "", 47, 14,
     "swl: expected 3 loads, one per radius, got 2"},
    {"malformed_load_unheld.yaml", "", 45, 3, "load 'payload': under-determined: nothing holds it"},
    {"malformed_missing_version.yaml", "", 2, 1,
     "missing key 'liftplan' (expected the scene format version, 'liftplan: 1')"},
    {"malformed_missing_vessel.yaml", "", 2, 1, "scene: missing key 'vessel'"},
    {"malformed_motion_csv_bad_cell.yaml", "motion_bad_cell.csv", 4, 14,
     "heave: expected a plain number, got '0.2 m'"},
    {"malformed_motion_csv_bad_header.yaml", "motion_bad_header.csv", 1, 20,
     "expected column 5 to be 'roll', got 'pitch[deg]'"},
    {"malformed_motion_csv_too_short.yaml", "motion_one_row.csv", 2, 1,
     "expected a header and at least two rows of motion, found 1 row"},
    {"malformed_negative_mass.yaml", "", 19, 15,
     "mass: expected a positive mass such as '75 t', got '-3'"},
    {"malformed_non_identifier_name.yaml", "", 11, 7,
     "expected a name (letters, digits, '_' or '-'), got 'main column'"},
    {"malformed_plan_attach_twice.yaml", "", 63, 14,
     "plan step 2: attach: 'sling_a' is already attached"},
    {"malformed_plan_detach_unattached.yaml", "", 64, 14,
     "plan step 2: detach: 'sling_a' is not attached"},
    {"malformed_plan_duplicate_step.yaml", "", 54, 11,
     "plan step 2: name: the name 'lift' is already used by an earlier step"},
    {"malformed_plan_sets_solved_tugger.yaml", "", 11, 34,
     "plan step 3: tuggers: the tension of 'tugger_aft' is solved by controller "
     "'crane.module_yaw', in force from the step that first sets it; change the yaw instead"},
    {"malformed_plan_set_wrong_unit.yaml", "", 53, 44,
     "set.crane.hoist: expected a length such as '12 m', got '15 deg' (an angle)"},
    {"malformed_rigging_unknown_type.yaml", "", 54, 11,
     "type: expected one of spreader_bar, shackle, sling, grommet, got 'slings'; did you mean "
     "'sling'?"},
    {"malformed_rope_damping_too_high.yaml", "", 41, 18,
     "damping: expected a fraction of critical damping below 1 such as '2 %', got '100 %'"},
    {"malformed_rope_ends_at_sheave.yaml", "", 38, 13,
     "path[1]: expected the rope to end at a winch or a thimble, found a sheave"},
    {"malformed_rope_parts_not_whole.yaml", "", 41, 16,
     "parts: expected a whole number from 1 to 64, got '2.5'"},
    {"malformed_rope_point_two_kinds.yaml", "", 38, 13,
     "path[1]: expected exactly one of 'winch', 'sheave' or 'thimble', found 2"},
    {"malformed_rope_starts_at_sheave.yaml", "", 37, 13,
     "path[0]: expected the rope to start at a winch or a thimble, found a sheave"},
    {"malformed_rope_thimble_in_middle.yaml", "", 38, 13,
     "path[1]: expected a sheave between the ends of the rope, found a thimble"},
    {"malformed_slewing_gear_drives_nothing.yaml", "", 33, 7,
     "actuator 'spare_gear': drives no DOF"},
    {"malformed_spreader_overdetermined.yaml", "", 52, 3,
     "spreader bar 'bar': over-determined: its couplings suppress 12 DOF (6 to 'crane.hook', "
     "6 to 'crane.aux_hook')"},
    {"malformed_spreader_yaw_names_actuator.yaml", "", 6, 30,
     "controller 'module_yaw': actuator: a spreader_yaw controller turns the bar by tugger "
     "winches; name the tuggers it drives with 'tugger' or 'tuggers'"},
    {"malformed_spreader_yaw_not_a_tugger.yaml", "", 6, 28,
     "controller 'module_yaw': tugger: expected a tugger (tuggers.NAME), 'sling_fwd' is a sling"},
    {"malformed_spreader_yaw_pinned_to_two_hooks.yaml", "", 7, 43,
     "controller 'bar_yaw': body: the yaw of 'spreader_main' is fixed by its couplings to "
     "'sheer_leg.main_ps' and 'sheer_leg.main_sb', not by tuggers"},
    {"malformed_top_level_list.yaml", "", 2, 1, "scene: expected a mapping of keys, found a list"},
    {"malformed_tugger_tension_not_tugger.yaml", "", 61, 15,
     "tuggers: expected a tugger, 'sling_a' is a sling"},
    {"malformed_type_list_for_map.yaml", "", 6, 9,
     "vessel: hull: expected a mapping of keys, found a list"},
    {"malformed_type_list_for_name.yaml", "", 16, 17, "parent: expected text, found a list"},
    {"malformed_type_map_for_number.yaml", "", 12, 15,
     "mass: expected a mass such as '75 t', found a mapping"},
    {"malformed_type_scalar_for_map.yaml", "", 4, 9,
     "vessel: expected a mapping of keys, found 'big_barge'"},
    {"malformed_unknown_key_actuator.yaml", "", 33, 59,
     "actuator 'hoist_winch': unknown key 'diametre'; did you mean 'diameter'?"},
    {"malformed_unknown_key_body.yaml", "", 20, 9,
     "body 'jib': unknown key 'cogg'; did you mean 'cog'?"},
    {"malformed_unknown_key_controller.yaml", "", 42, 53,
     "controller 'slew': unknown key 'limit' (known keys: actuator, actuators, body, hook, "
     "sheave, tugger, tuggers, type)"},
    {"malformed_unknown_key_crane.yaml", "", 44, 5,
     "crane 'crane': unknown key 'load_chart'; did you mean 'load_charts'?"},
    {"malformed_unknown_key_plan_step.yaml", "", 53, 5,
     "plan step 1: unknown key 'waitt'; did you mean 'wait'?"},
    {"malformed_unknown_key_rope.yaml", "", 41, 9,
     "rope 'hoist': unknown key 'part'; did you mean 'parts'?"},
    {"malformed_unknown_key_top.yaml", "", 51, 1,
     "scene: unknown key 'plans'; did you mean 'plan'?"},
    {"malformed_unknown_key_vessel.yaml", "", 5, 3,
     "vessel: unknown key 'heal'; did you mean 'heel'?"},
    {"malformed_unknown_unit.yaml", "", 12, 15,
     "mass: unknown unit 'tons' in '50 tons'; a mass takes kg, t"},
    {"malformed_value_missing.yaml", "", 28, 9,
     "mass: expected a mass such as '75 t', found nothing"},
    {"malformed_vector_two_components.yaml", "", 9, 11,
     "base: expected a list of three values [x, y, z]"},
    {"malformed_version_not_number.yaml", "", 2, 11,
     "liftplan: expected format version 1, got 'one'"},
    {"malformed_winch_drives_joint.yaml", "", 18, 21, "joint: rz: 'crane.hoist_winch' is a winch"},
    {"malformed_winch_unused.yaml", "", 34, 7,
     "actuator 'aux_winch': no rope starts or ends at this winch"},
    {"malformed_wrong_dimension.yaml", "", 12, 15,
     "mass: expected a mass such as '75 t', got '50 m' (a length); units for a mass: kg, t"},
    {"malformed_wrong_version.yaml", "", 2, 11, "liftplan: expected format version 1, got '2'"},
    {"malformed_yaml_bad_indent.yaml", "", 19, 11, "check the indentation"},
    {"malformed_yaml_tab.yaml", "", 5, 1, "expected spaces for indentation, found a tab"},
    {"malformed_yaml_unclosed_brace.yaml", "", 6, 9,
     "invalid YAML: expected '}' to close the mapping opened here"},
    {"malformed_zero_sheave_diameter.yaml", "", 23, 72,
     "sheaves.tip: diameter: expected a positive length such as '12 m', got '0 m'"},
};

std::string ReplaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Runs `liftplan check` and checks the one error it must report.
void ExpectOneError(const std::vector<std::string>& args, const std::string& location,
                    const std::vector<std::string>& messages) {
  std::ostringstream out, err;
  const int code = RunCli(args, out, err);
  EXPECT_EQ(code, 2);
  EXPECT_EQ(out.str(), "");
  const std::vector<std::string> lines = Lines(err.str());
  ASSERT_EQ(lines.size(), 2u) << "expected one error and the summary line, got:\n" << err.str();
  const std::string prefix = location + ": error: ";
  ASSERT_EQ(lines[0].substr(0, prefix.size()), prefix) << "stderr:\n" << err.str();
  const std::string message = lines[0].substr(prefix.size());
  for (const std::string& m : messages) {
    EXPECT_NE(message.find(m), std::string::npos)
        << "expected the message to contain\n  " << m << "\ngot\n  " << message;
  }
  EXPECT_EQ(lines[1], "1 error; nothing was written");
}

class MalformedSceneTest : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(MalformedSceneTest, ReportsTheErrorWhereItWasWritten) {
  const MalformedCase& c = GetParam();
  const std::string path = kDataDir + "/" + c.scene;
  ASSERT_TRUE(fs::is_regular_file(path)) << path;
  const std::string at = c.at_file[0] == '\0' ? path : kDataDir + "/" + c.at_file;
  ExpectOneError({"check", path},
                 at + ":" + std::to_string(c.line) + ":" + std::to_string(c.column),
                 {ReplaceAll(c.message, "@DATA@", kDataDir)});
}

std::string CaseName(const ::testing::TestParamInfo<MalformedCase>& info) {
  std::string name = fs::path(info.param.scene).stem().string();
  name = name.substr(std::string("malformed_").size());
  for (char& ch : name) {
    if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedSceneTest, ::testing::ValuesIn(kCases), CaseName);

// No file of the corpus goes untested, and the corpus stays large.
TEST(MalformedCorpusTest, EveryFileIsInTheTable) {
  std::set<std::string> in_table;
  for (const MalformedCase& c : kCases) {
    EXPECT_TRUE(in_table.insert(c.scene).second) << "listed twice: " << c.scene;
  }
  int count = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(kDataDir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("malformed_", 0) != 0 || e.path().extension() != ".yaml") continue;
    ++count;
    EXPECT_EQ(in_table.count(name), 1u) << name << " is not in the table of malformed_test.cpp";
  }
  EXPECT_GE(count, 40);
  EXPECT_EQ(static_cast<size_t>(count), in_table.size());
}

// --set errors are located on the command line: --set:N:COLUMN for the Nth --set.
struct SetCase {
  std::vector<std::string> sets;
  const char* location;
  std::vector<std::string> messages;
};

TEST(MalformedSetTest, ReportsTheErrorOnTheCommandLine) {
  const std::string scene = std::string(LIFTPLAN_SOURCE_DIR) + "/scenes/e4_simple_crane.yaml";
  const std::vector<SetCase> cases = {
      {{"vessel.heel"},
       "--set:1:1",
       {"expected PATH=VALUE such as 'vessel.heel=3deg', got 'vessel.heel'"}},
      {{"=3 deg"}, "--set:1:1", {"expected PATH=VALUE", "got '=3 deg'"}},
      {{"cranes.nocrane.base=[0 m, 0 m, 0 m]"},
       "--set:1:1",
       {"--set cranes.nocrane.base: 'cranes.nocrane' names nothing in the scene",
        "expected one of the keys of 'cranes': crane"}},
      {{"plan.99.name=start"},
       "--set:1:1",
       {"--set plan.99.name: 'plan' is a list of ", "expected an index below ", "got '99'"}},
      {{"vessel.heel=3 kg"},
       "--set:1:13",
       {"vessel: heel: expected an angle such as '45 deg', got '3 kg' (a mass)"}},
      {{"vessel.heel=1 deg", "vessel.trim=4 m"},
       "--set:2:13",
       {"vessel: trim: expected an angle such as '45 deg', got '4 m' (a length)"}},
      {{"vessel.heel=[1"}, "--set:1:13", {"expected a YAML value after 'vessel.heel=', got '[1'"}},
      {{"cranes.crane.bodies.column.mas=5 t"},
       "--set:1:28",
       {"unknown key 'mas'; did you mean 'mass'?"}},
      {{"vessel.heel.x=1"},
       "--set:1:1",
       {"--set vessel.heel.x: 'vessel.heel' is '", "which has no key 'x'"}},
  };
  for (const SetCase& c : cases) {
    std::vector<std::string> args{"check", scene};
    std::string shown;
    for (const std::string& s : c.sets) {
      args.push_back("--set");
      args.push_back(s);
      shown += " --set '" + s + "'";
    }
    SCOPED_TRACE("liftplan check e4_simple_crane.yaml" + shown);
    ExpectOneError(args, c.location, c.messages);
  }
}

}  // namespace
}  // namespace liftplan
