// Includes, overrides and --set: the document layer and what the compiler makes of it.
#include "engine/compile/document.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/compile/compiler.h"

namespace liftplan {
namespace {

const std::string kData = LIFTPLAN_TEST_DATA_DIR;
const std::string kScene = kData + "/doc/doc_scene.yaml";

std::optional<SceneModel> Compile(const std::vector<std::string>& sets, Diagnostics& diag) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(Override{s});
  return CompileScene(kScene, overrides, diag);
}

const Body& BodyNamed(const SceneModel& m, const std::string& name) {
  const int i = m.FindBody(name);
  EXPECT_GE(i, 0) << name;
  return m.bodies.at(i);
}

TEST(Include, CraneDefinedOnceIsInstantiatedTwice) {
  Diagnostics diag;
  std::optional<SceneModel> m = Compile({}, diag);
  ASSERT_TRUE(m) << diag.Format();
  ASSERT_EQ(m->cranes.size(), 2u);
  EXPECT_EQ(m->cranes[0].name, "aft");
  EXPECT_EQ(m->cranes[1].name, "fwd");
  // Short names inside an included crane resolve within that crane.
  EXPECT_EQ(BodyNamed(*m, "aft.hook").primary.parent, m->FindBody("aft.column"));
  EXPECT_EQ(BodyNamed(*m, "fwd.hook").primary.parent, m->FindBody("fwd.column"));
  EXPECT_EQ(m->ropes[m->FindRope("fwd.hoist")].path[0].index, m->FindActuator("fwd.winch"));
  // The including mapping's own keys win over the included file.
  EXPECT_DOUBLE_EQ(m->cranes[0].base.x(), -20.0);
  EXPECT_DOUBLE_EQ(m->cranes[1].base.x(), 20.0);
  // The crane base moves the root body.
  EXPECT_DOUBLE_EQ(BodyNamed(*m, "aft.column").primary.translation.x(), -20.0);
}

TEST(Include, LaterIncludesAndOwnKeysOverrideEarlierOnes) {
  Diagnostics diag;
  std::optional<SceneModel> m = Compile({}, diag);
  ASSERT_TRUE(m) << diag.Format();
  EXPECT_DOUBLE_EQ(BodyNamed(*m, "aft.column").mass, 50000.0);
  EXPECT_DOUBLE_EQ(BodyNamed(*m, "fwd.column").mass, 80000.0);  // doc_crane_heavy.yaml
  EXPECT_DOUBLE_EQ(BodyNamed(*m, "aft.hook").mass, 5000.0);
  EXPECT_DOUBLE_EQ(BodyNamed(*m, "fwd.hook").mass, 7000.0);  // the scene's own key
  // Keys the override leaves alone survive the merge.
  EXPECT_EQ(BodyNamed(*m, "fwd.column").vertices.size(), 2u);
  EXPECT_EQ(BodyNamed(*m, "fwd.hook").shape.kind, Shape::Kind::kSphere);
}

TEST(Include, LocationsPointIntoTheFileThatHoldsTheValue) {
  Diagnostics diag;
  std::optional<DocNode> doc = LoadDocument(kScene, {}, diag);
  ASSERT_TRUE(doc) << diag.Format();
  const DocNode* aft = doc->Find("cranes")->Find("aft");
  const DocNode* mass = aft->Find("bodies")->Find("column")->Find("mass");
  ASSERT_NE(mass, nullptr);
  EXPECT_EQ(mass->loc.file, kData + "/doc/doc_crane.yaml");
  EXPECT_EQ(mass->loc.line, 5);
  EXPECT_EQ(mass->loc.column, 11);
  const DocNode* fwd_mass =
      doc->Find("cranes")->Find("fwd")->Find("bodies")->Find("column")->Find("mass");
  EXPECT_EQ(fwd_mass->loc.file, kData + "/doc/doc_crane_heavy.yaml");
  EXPECT_EQ(fwd_mass->loc.line, 4);
  const DocNode* base = aft->Find("base");
  EXPECT_EQ(base->loc.file, kScene);
  EXPECT_EQ(base->loc.line, 8);
}

TEST(Set, OverridesAValueByItsDottedPath) {
  Diagnostics diag;
  std::optional<SceneModel> m =
      Compile({"vessel.heel=3deg", "cranes.fwd.bodies.column.mass=100t"}, diag);
  ASSERT_TRUE(m) << diag.Format();
  EXPECT_NEAR(m->vessel.heel, 3.0 * 3.14159265358979323846 / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(BodyNamed(*m, "fwd.column").mass, 100000.0);
  EXPECT_DOUBLE_EQ(BodyNamed(*m, "aft.column").mass, 50000.0);
}

TEST(Set, ReachesListItemsByIndexAndKeysThatHoldDots) {
  Diagnostics diag;
  std::optional<SceneModel> m =
      Compile({"plan.0.name=lift-off", "plan.0.set.aft.payout=15 m"}, diag);
  ASSERT_TRUE(m) << diag.Format();
  ASSERT_EQ(m->plan.size(), 1u);
  EXPECT_EQ(m->plan[0].name, "lift-off");
  ASSERT_EQ(m->plan[0].set.size(), 1u);
  EXPECT_DOUBLE_EQ(m->plan[0].set[0].value, 15.0);
}

TEST(Set, TakesYamlValuesSuchAsLists) {
  Diagnostics diag;
  std::optional<SceneModel> m = Compile({"cranes.aft.base=[1 m, 2 m, 3 m]"}, diag);
  ASSERT_TRUE(m) << diag.Format();
  EXPECT_EQ(m->cranes[0].base, Eigen::Vector3d(1.0, 2.0, 3.0));
}

TEST(Set, AddsAMissingLastKeyThatTheCompilerKnows) {
  Diagnostics diag;
  std::optional<SceneModel> m = Compile({"vessel.trim=2deg"}, diag);
  ASSERT_TRUE(m) << diag.Format();
  EXPECT_NEAR(m->vessel.trim, 2.0 * 3.14159265358979323846 / 180.0, 1e-15);
}

TEST(Set, AnUnknownNewKeyIsRefusedWhereItWasTyped) {
  Diagnostics diag;
  std::optional<SceneModel> m = Compile({"vessel.heel=1deg", "vessel.hele=3deg"}, diag);
  ASSERT_FALSE(m);
  ASSERT_EQ(diag.errors().size(), 1u);
  EXPECT_EQ(FormatDiagnostic(diag.errors()[0])
                .rfind("--set:2:8: error: vessel: unknown key 'hele'; "
                       "did you mean 'heel'?",
                       0),
            0u)
      << diag.Format();
}

TEST(Set, APathThatNamesNothingIsAnError) {
  Diagnostics diag;
  EXPECT_FALSE(Compile({"cranes.mid.base=[0, 0, 0]"}, diag));
  EXPECT_EQ(diag.Format(),
            "--set:1:1: error: --set cranes.mid.base: 'cranes.mid' names nothing "
            "in the scene; expected one of the keys of 'cranes': aft, fwd\n");
}

TEST(Set, AWrongValueIsReportedAtTheCommandLine) {
  Diagnostics diag;
  EXPECT_FALSE(Compile({"vessel.heel=3 kg"}, diag));
  ASSERT_EQ(diag.errors().size(), 1u);
  EXPECT_EQ(diag.errors()[0].loc.file, "--set");
  EXPECT_EQ(diag.errors()[0].loc.line, 1);
  EXPECT_EQ(diag.errors()[0].loc.column, 13);
  EXPECT_NE(diag.errors()[0].message.find("expected an angle such as '45 deg', got '3 kg'"),
            std::string::npos);
}

TEST(Document, DuplicateKeysAreRefused) {
  Diagnostics diag;
  EXPECT_FALSE(LoadDocumentFromString("a: 1\nb: 2\na: 3\n", "dup.yaml", {}, diag));
  EXPECT_EQ(diag.Format(), "dup.yaml:3:1: error: duplicate key 'a' (first given at line 1)\n");
}

TEST(Document, MergeKeysFillInWhatTheMappingDoesNotGive) {
  Diagnostics diag;
  std::optional<DocNode> doc = LoadDocumentFromString(
      "a: &base {x: 1, y: 2}\nb:\n  <<: *base\n  y: 3\n", "merge.yaml", {}, diag);
  ASSERT_TRUE(doc) << diag.Format();
  const DocNode* b = doc->Find("b");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->Find("<<"), nullptr);
  EXPECT_EQ(b->Find("x")->scalar, "1");
  EXPECT_EQ(b->Find("y")->scalar, "3");
  // The merged value points at the anchor, where it is written.
  EXPECT_EQ(b->Find("x")->loc.line, 1);
  EXPECT_EQ(b->Find("y")->loc.line, 4);
}

TEST(Document, AMergeKeyMustNameAMapping) {
  Diagnostics diag;
  EXPECT_FALSE(LoadDocumentFromString("a: &v 5\nb:\n  <<: *v\n", "merge.yaml", {}, diag));
  EXPECT_NE(diag.Format().find("merge.yaml:1:4: error: <<: expected an alias of a mapping"),
            std::string::npos)
      << diag.Format();
}

TEST(Compiler, ReportsSeveralErrorsAtOnceInFileOrder) {
  Diagnostics diag;
  EXPECT_FALSE(CompileScene(kData + "/doc/doc_three_errors.yaml", {}, diag));
  const std::string f = kData + "/doc/doc_three_errors.yaml";
  ASSERT_EQ(diag.errors().size(), 3u) << diag.Format();
  EXPECT_EQ(FormatDiagnostic(diag.errors()[0])
                .rfind(f + ":4:9: error: vessel: heel: expected an angle", 0),
            0u);
  EXPECT_EQ(FormatDiagnostic(diag.errors()[1])
                .rfind(f + ":7:11: error: crane 'crane': base: expected a list of three", 0),
            0u);
  EXPECT_EQ(FormatDiagnostic(diag.errors()[2]),
            f + ":10:15: error: crane 'crane', body 'column': mass: expected a positive mass such "
                "as '75 t', got '-50 t'");
}

TEST(Compiler, ReadsAVesselMotionFileWithUnitsInTheHeader) {
  Diagnostics diag;
  std::optional<SceneModel> m = Compile({"vessel.motion={file: doc_motion.csv}"}, diag);
  // A --set value's relative path resolves against the working directory, so name it fully.
  ASSERT_FALSE(m);
  diag = Diagnostics();
  m = Compile({"vessel.motion={file: " + kData + "/doc/doc_motion.csv}"}, diag);
  ASSERT_TRUE(m) << diag.Format();
  ASSERT_TRUE(m->vessel.has_motion);
  ASSERT_EQ(m->vessel.motion.time.size(), 5u);
  EXPECT_DOUBLE_EQ(m->vessel.motion.time[1], 2.5);
  EXPECT_DOUBLE_EQ(m->vessel.motion.q[1][2], 1.0);                                   // heave, m
  EXPECT_DOUBLE_EQ(m->vessel.motion.q[1][3], 2.0 * 3.14159265358979323846 / 180.0);  // roll
  EXPECT_DOUBLE_EQ(m->vessel.motion.q[3][3], -2.0 * 3.14159265358979323846 / 180.0);
}

}  // namespace
}  // namespace liftplan
