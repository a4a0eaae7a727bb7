// The contacts file (JSON) and the report's JSON.
#include "TestSupport.h"
#include "io/ContactsFile.h"
#include "util/Error.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace graspbox;

namespace
{
const char* kFull = R"({
  "contacts": [
    {"position": [0.05, 0.0, 0.0], "normal": [-2.0, 0.0, 0.0], "link": 3},
    {"position": [-0.05, 0.02, 0.0], "normal": [1.0, 0.0, 0.0]},
    {"position": [-0.05, -0.02, 0.0], "normal": [1.0, 0.0, 0.0]}
  ],
  "mu": 0.4, "k": 6, "f_max": 12.5, "alpha": 0.3, "delta_f": 0.2, "rho": 0.1,
  "center_of_mass": [0.0, 0.0, 0.01], "mass": 0.25, "gravity": [0.0, -9.81, 0.0],
  "final_test": "combination"
})";

std::string writeTemp(const std::string& name, const std::string& text)
{
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

void expectLoadError(const std::string& text, const std::string& fault)
{
  try
  {
    parseContactsJson(text, "case.json");
    ADD_FAILURE() << "no error for " << text;
  }
  catch (const LoadError& e)
  {
    EXPECT_EQ(e.file(), "case.json");
    EXPECT_NE(e.fault().find(fault), std::string::npos) << e.what() << " | wanted: " << fault;
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}
} // namespace

TEST(ContactsFile, ReadsEveryKey)
{
  const std::string path = writeTemp("graspbox_contacts_full.json", kFull);
  const ContactsProblem p = loadContactsFile(path);
  std::filesystem::remove(path);
  ASSERT_EQ(p.contacts.size(), 3u);
  EXPECT_TRUE(graspbox::test::isApprox(p.contacts[0].normal, Eigen::Vector3d(-1, 0, 0), 1e-15));
  EXPECT_EQ(p.contacts[0].link, 3);
  EXPECT_EQ(p.contacts[1].link, -1);
  EXPECT_TRUE(graspbox::test::isApprox(p.contacts[2].position, Eigen::Vector3d(-0.05, -0.02, 0)));
  EXPECT_DOUBLE_EQ(p.params.mu, 0.4);
  EXPECT_EQ(p.params.k, 6);
  EXPECT_DOUBLE_EQ(p.params.f_max, 12.5);
  EXPECT_DOUBLE_EQ(p.params.alpha, 0.3);
  EXPECT_DOUBLE_EQ(p.params.delta_f, 0.2);
  EXPECT_DOUBLE_EQ(p.params.rho, 0.1);
  EXPECT_TRUE(graspbox::test::isApprox(p.params.centerOfMass, Eigen::Vector3d(0, 0, 0.01)));
  EXPECT_DOUBLE_EQ(p.params.mass, 0.25);
  EXPECT_TRUE(graspbox::test::isApprox(p.params.gravity, Eigen::Vector3d(0, -9.81, 0)));
  EXPECT_EQ(p.params.finalTest, ClosureParameters::FinalTest::CombinationHull);
}

TEST(ContactsFile, MissingKeysTakeTheDocumentedDefaults)
{
  const ContactsProblem p =
    parseContactsJson(R"({"contacts": [{"position": [0,0,0], "normal": [0,0,1]}]})");
  EXPECT_DOUBLE_EQ(p.params.mu, 0.5);
  EXPECT_EQ(p.params.k, 8);
  EXPECT_DOUBLE_EQ(p.params.f_max, 10.0);
  EXPECT_DOUBLE_EQ(p.params.alpha, 0.5);
  EXPECT_DOUBLE_EQ(p.params.delta_f, 0.1);
  EXPECT_DOUBLE_EQ(p.params.rho, 0.0);
  EXPECT_DOUBLE_EQ(p.params.mass, 0.5);
  EXPECT_TRUE(graspbox::test::isApprox(p.params.gravity, Eigen::Vector3d(0, 0, -9.81)));
  EXPECT_TRUE(graspbox::test::isApprox(p.params.centerOfMass, Eigen::Vector3d::Zero()));
  EXPECT_EQ(p.params.finalTest, ClosureParameters::FinalTest::FastExact);
}

TEST(ContactsFile, RoundTripsThroughItsWriter)
{
  const ContactsProblem a = parseContactsJson(kFull);
  const ContactsProblem b = parseContactsJson(contactsProblemToJson(a));
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i)
  {
    EXPECT_TRUE(graspbox::test::isApprox(a.contacts[i].position, b.contacts[i].position, 0.0));
    EXPECT_TRUE(graspbox::test::isApprox(a.contacts[i].normal, b.contacts[i].normal, 0.0));
    EXPECT_EQ(a.contacts[i].link, b.contacts[i].link);
  }
  EXPECT_EQ(contactsProblemToJson(a), contactsProblemToJson(b));
}

TEST(ContactsFile, MissingFileIsALoadError)
{
  const std::string path =
    (std::filesystem::temp_directory_path() / "graspbox_no_such.json").string();
  try
  {
    loadContactsFile(path);
    ADD_FAILURE();
  }
  catch (const LoadError& e)
  {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.fault().find("cannot open"), std::string::npos);
  }
}

TEST(ContactsFile, BadInputIsALoadErrorNamingTheFault)
{
  const std::string c = R"("contacts": [{"position": [0,0,0], "normal": [0,0,1]}])";
  expectLoadError("{\"contacts\": [", "malformed JSON");
  expectLoadError("[1, 2]", "top level");
  expectLoadError("{}", "no \"contacts\"");
  expectLoadError(R"({"contacts": []})", "empty");
  expectLoadError(R"({"contacts": {}})", "must be an array");
  expectLoadError(R"({"contacts": [{"normal": [0,0,1]}]})", "no \"position\"");
  expectLoadError(R"({"contacts": [{"position": [0,0,0]}]})", "no \"normal\"");
  expectLoadError(R"({"contacts": [{"position": [0,0], "normal": [0,0,1]}]})", "array of 3");
  expectLoadError(R"({"contacts": [{"position": [0,"a",0], "normal": [0,0,1]}]})", "number");
  expectLoadError(R"({"contacts": [{"position": [0,0,0], "normal": [0,0,0]}]})", "zero");
  expectLoadError(R"({"contacts": [{"position": [0,0,0], "normal": [0,0,1], "force": 1}]})",
    "unknown key \"force\"");
  expectLoadError("{" + c + R"(, "mu": "high"})", "\"mu\" must be a number");
  expectLoadError("{" + c + R"(, "mu": 0})", "mu must be > 0");
  expectLoadError("{" + c + R"(, "mu": -0.5})", "mu must be > 0");
  expectLoadError("{" + c + R"(, "k": 2})", "k must be");
  expectLoadError("{" + c + R"(, "k": 8.5})", "\"k\" must be an integer");
  expectLoadError("{" + c + R"(, "f_max": 0})", "f_max must be > 0");
  expectLoadError("{" + c + R"(, "alpha": -1})", "alpha");
  expectLoadError("{" + c + R"(, "rho": -0.1})", "rho");
  expectLoadError("{" + c + R"(, "mass": -1})", "mass");
  expectLoadError("{" + c + R"(, "gravity": [0, 0]})", "\"gravity\" must be an array of 3");
  expectLoadError("{" + c + R"(, "center_of_mass": 3})", "center_of_mass");
  expectLoadError("{" + c + R"(, "final_test": "slow"})", "final_test");
  expectLoadError("{" + c + R"(, "final_test": 1})", "final_test");
  expectLoadError("{" + c + R"(, "fmax": 3})", "unknown key \"fmax\"");
  expectLoadError("{" + c + R"(, "mu": 1e999})", "malformed JSON"); // number overflow
}

TEST(ClosureReportJson, HasTheDocumentedKeysAndIsDeterministic)
{
  const ContactsProblem p = parseContactsJson(kFull);
  ContactsProblem fast = p;
  fast.params.finalTest = ClosureParameters::FinalTest::FastExact;
  const ClosureReport r = evaluateClosure(fast.contacts, fast.params);
  const auto j = nlohmann::json::parse(closureReportToJson(r, true));
  for (const char* key :
    { "closed", "force_closure", "holds", "epsilon", "hold_margin", "final_test", "rho",
      "hull_facets", "combination_hull_facets", "reason", "ellipsoid", "timing_ms" })
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : { "value", "f", "ok", "rcond", "sphere_value", "reason" })
    EXPECT_TRUE(j["ellipsoid"].contains(key)) << key;
  for (const char* key : { "ellipsoid", "union_hull", "hold", "total" })
    EXPECT_TRUE(j["timing_ms"].contains(key)) << key;
  EXPECT_EQ(j["force_closure"].get<bool>(), r.forceClosure);
  EXPECT_EQ(j["holds"].get<bool>(), r.holds);
  EXPECT_DOUBLE_EQ(j["epsilon"].get<double>(), r.epsilon);
  EXPECT_DOUBLE_EQ(j["ellipsoid"]["value"].get<double>(), r.ellipsoid.value);
  EXPECT_DOUBLE_EQ(j["rho"].get<double>(), 0.1);
  EXPECT_EQ(j["final_test"].get<std::string>(), "fast");
  EXPECT_EQ(j["hull_facets"].get<int>(), r.hullFacets);
  // Without timing, two evaluations give the same text byte for byte.
  const ClosureReport again = evaluateClosure(fast.contacts, fast.params);
  const std::string a = closureReportToJson(r, false), b = closureReportToJson(again, false);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.find("timing_ms"), std::string::npos);
  EXPECT_EQ(a.find("nan"), std::string::npos);
}
