// graspbox-cli end to end: exit codes, one-line errors naming the file, and the documented JSON
// keys.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

namespace
{

struct CliRun
{
  int code = -1;
  std::string out, err;
};

fs::path scratch()
{
  static const fs::path dir = []
  {
    fs::path d = fs::temp_directory_path() / ("graspbox_cli_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

CliRun run(const std::string& args)
{
  const fs::path errFile = scratch() / "stderr.txt";
  const std::string cmd =
    std::string("\"") + GRASPBOX_CLI + "\" " + args + " 2>\"" + errFile.string() + "\"";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p)
    return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0)
    r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(errFile);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

std::string write(const std::string& name, const std::string& text)
{
  const fs::path p = scratch() / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p.string();
}

std::string resources()
{
  return std::string(GRASPBOX_SOURCE_DIR) + "/resources";
}

std::string shared()
{
  std::error_code ec;
  return fs::is_directory(GRASPBOX_SHARED_DIR "/models", ec) ? GRASPBOX_SHARED_DIR : "";
}

/// The error is one line, names the file and says what is wrong.
void expectOneLineError(const CliRun& r, const std::string& file, const std::string& fault)
{
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(fault), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.find("nan"), std::string::npos) << r.err;
}

const char* kBoxUrdf =
  R"(<robot name="r"><link name="a"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
<link name="b"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
<limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)";

} // namespace

TEST(CliInfo, DefaultSceneReportsThe24DofArmHandAndTheVase)
{
  const CliRun r = run("info --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["dof"], 24);
  EXPECT_EQ(j["independent_dof"], 20);
  ASSERT_EQ(j["joints"].size(), 24u);
  int mimic = 0;
  for (const auto& jt : j["joints"])
  {
    for (const char* k : { "name", "type", "lower", "upper" })
      EXPECT_TRUE(jt.contains(k)) << k;
    EXPECT_LE(jt["lower"].get<double>(), jt["upper"].get<double>());
    mimic += jt.contains("mimic");
  }
  EXPECT_EQ(mimic, 4);
  EXPECT_GT(j["links"].size(), 20u);
  const json& o = j["object"];
  EXPECT_EQ(o["mass"], 0.5);
  EXPECT_GT(o["triangles"].get<int>(), 100);
  EXPECT_TRUE(o["closed"].get<bool>());
  EXPECT_GT(o["volume"].get<double>(), 0.0);
  EXPECT_EQ(o["center_of_mass"].size(), 3u);
  // The vase stands on the table top (z = 0.75 m): its bounds start there.
  EXPECT_NEAR(o["bounds"]["min"][2].get<double>(), 0.75, 1e-6);
  EXPECT_TRUE(j["initial_posture_collision_free"].get<bool>());
  EXPECT_EQ(j["styles"].size(), 6u);
}

TEST(CliInfo, TextFormAndVersion)
{
  const CliRun r = run("info");
  ASSERT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("dof: 24"), std::string::npos);
  const CliRun v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out.rfind("graspbox-cli ", 0), 0u) << v.out;
}

TEST(CliInfo, EveryObjectResourceLoadsWithItsMass)
{
  for (const auto& [name, mass] : std::vector<std::pair<std::string, double>>{
         { "vase", 0.5 }, { "cellular_phone", 0.1 }, { "shaver", 0.2 }, { "box", 0.3 } })
  {
    const CliRun r =
      run("info --json --object " + resources() + "/objects/" + name + ".object.yaml");
    ASSERT_EQ(r.code, 0) << name << r.err;
    EXPECT_DOUBLE_EQ(json::parse(r.out)["object"]["mass"].get<double>(), mass) << name;
  }
}

TEST(CliInfo, SharedRobotsLoadWithAllTheirJoints)
{
  if (shared().empty())
    GTEST_SKIP() << "no ../shared on this machine";
  const std::string robots = shared() + "/models/robots/dex-urdf/robots/";
  for (const auto& [file, dof] : std::vector<std::pair<std::string, int>>{
         { "arms/iiwa7/iiwa7.urdf", 7 }, { "hands/allegro_hand/allegro_hand_right.urdf", 16 },
         { "hands/barrett_hand/bhand_model.urdf", 8 } })
  {
    const CliRun r = run("info --json --robot " + robots + file);
    ASSERT_EQ(r.code, 0) << file << r.err;
    EXPECT_EQ(json::parse(r.out)["dof"], dof) << file;
  }
}

TEST(CliInfo, SharedObjectsLoadWithTheirMassesAndClosedSurfaces)
{
  if (shared().empty())
    GTEST_SKIP() << "no ../shared on this machine";
  const std::string dir = shared() + "/models/objects/ycb/ycb/";
  for (const auto& [name, mass] : std::vector<std::pair<std::string, double>>{
         { "mustard_bottle", 0.603 }, { "cracker_box", 0.411 }, { "sugar_box", 0.514 },
         { "gelatin_box", 0.097 }, { "tomato_soup_can", 0.349 }, { "banana", 0.066 },
         { "mug", 0.118 }, { "power_drill", 0.895 }, { "scissors", 0.082 }, { "bowl", 0.147 } })
  {
    const CliRun r = run("info --json --object " + dir + name + ".urdf");
    ASSERT_EQ(r.code, 0) << name << r.err;
    const json o = json::parse(r.out)["object"];
    EXPECT_DOUBLE_EQ(o["mass"].get<double>(), mass) << name;
    EXPECT_GT(o["volume"].get<double>(), 0.0) << name;
    EXPECT_GT(o["area"].get<double>(), 0.0) << name;
  }
}

TEST(CliInfo, AnObjectWithoutAPoseRestsOnTheTable)
{
  if (shared().empty())
    GTEST_SKIP() << "no ../shared on this machine";
  // The built-in table's top is z = 0.75, x 0.30..0.95, y -0.60..0.30 (resources/scenes/table.urdf);
  // the robot stands at the origin, so the spot is the near half's centre (0.4625, -0.15).
  const std::string dir = shared() + "/models/objects/ycb/ycb/";
  for (const char* name : { "mustard_bottle", "tomato_soup_can", "banana", "mug", "cracker_box" })
  {
    const CliRun r = run(std::string("info --json --object ") + dir + name + ".urdf");
    ASSERT_EQ(r.code, 0) << name << r.err;
    const json o = json::parse(r.out)["object"];
    EXPECT_TRUE(o["placed_on_support"].get<bool>()) << name;
    EXPECT_EQ(o["support"], "table/table") << name;
    EXPECT_NEAR(o["bounds"]["min"][2].get<double>(), 0.75, 1e-9) << name;
    EXPECT_NEAR(o["center_of_mass"][0].get<double>(), 0.4625, 0.02) << name;
    EXPECT_NEAR(o["center_of_mass"][1].get<double>(), -0.15, 0.02) << name;
    ASSERT_FALSE(o["rest_poses"].empty()) << name;
    // YCB's files stand their objects upright: the default rest keeps the file's orientation.
    const json& qwxyz = o["pose"]["quaternion_wxyz"];
    EXPECT_NEAR(std::abs(qwxyz[0].get<double>()), 1.0, 1e-12) << name;
  }
  // Another rest turns it over; --object-pose puts it exactly where asked.
  const CliRun side = run("info --json --object-rest 0 --object " + dir + "cracker_box.urdf");
  ASSERT_EQ(side.code, 0) << side.err;
  const json so = json::parse(side.out)["object"];
  EXPECT_EQ(so["rest"], 0);
  EXPECT_NEAR(so["bounds"]["min"][2].get<double>(), 0.75, 1e-9);
  EXPECT_LT(so["bounds"]["max"][2].get<double>(), 0.75 + 0.1); // lying flat: < its 0.21 m height
  const CliRun at = run("info --json --object-pose 0.5 -0.3 0.9 0 0 1.5707963267948966 --object " +
    dir + "mustard_bottle.urdf");
  ASSERT_EQ(at.code, 0) << at.err;
  const json ao = json::parse(at.out)["object"];
  EXPECT_FALSE(ao["placed_on_support"].get<bool>());
  EXPECT_NEAR(ao["pose"]["position"][0].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(ao["pose"]["position"][2].get<double>(), 0.9, 1e-12);
  EXPECT_NEAR(ao["pose"]["rotation"][1][0].get<double>(), 1.0, 1e-12); // yaw 90 deg: x -> y
}

TEST(CliInfo, ImpossibleObjectPosesAreOneLineErrors)
{
  // The vase's file pose stands it on the table; 5 cm lower it would sink into the table top.
  const std::string vase = resources() + "/objects/vase.object.yaml";
  const CliRun sunk = run("info --object-pose 0.45 -0.28 0.70 0 0 0 --object " + vase);
  EXPECT_NE(sunk.code, 0);
  expectOneLineError(sunk, vase, "into the support surface");
  const CliRun rest = run("info --object-rest 999 --object " + vase);
  EXPECT_NE(rest.code, 0);
  expectOneLineError(rest, vase, "rest 999 does not exist");
  EXPECT_NE(run("info --object-pose 1 2 3").code, 0); // six numbers
}

TEST(CliPlan, ClosureParametersFromTheCommandLineAreUsedAndReported)
{
  const CliRun r =
    run("plan --json --samples 5 --mu 0.3 --k 6 --f-max 5 --alpha 0.4 --delta-f 0.05");
  ASSERT_TRUE(r.code == 0 || r.code == 3) << r.err; // found or not, the JSON is printed
  const json c = json::parse(r.out)["closure_parameters"];
  EXPECT_EQ(c["mu"].get<double>(), 0.3);
  EXPECT_EQ(c["k"].get<int>(), 6);
  EXPECT_EQ(c["f_max"].get<double>(), 5.0);
  EXPECT_EQ(c["alpha"].get<double>(), 0.4);
  EXPECT_EQ(c["delta_f"].get<double>(), 0.05);
  EXPECT_EQ(c["final_test"], "fast");
  EXPECT_EQ(c["prefilter"], "none");
  // A margin no ellipsoid reaches, with eq. 3 gating: every sample stops at the ellipsoid test.
  const CliRun none = run("plan --json --samples 5 --delta-f 1000 --prefilter ellipsoid");
  EXPECT_EQ(none.code, 3) << none.err;
  const json j = json::parse(none.out);
  EXPECT_FALSE(j["found"].get<bool>());
  EXPECT_GT(j["rejections"]["ellipsoid"].get<int>(), 0);
  EXPECT_EQ(j["rejections"]["qhull"].get<int>(), 0);
  EXPECT_EQ(run("plan --mu 0").code, 2);
  EXPECT_EQ(run("plan --k 2").code, 2);
}

TEST(CliPlan, ANoGraspSaysWhyWithThePalmPosesCauses)
{
  // The vase 2.5 m in front of the robot, far beyond the arm's reach (under 1 m): no nominal palm
  // pose has arm IK, and the closest one misses by more than a metre.
  const CliRun r = run("plan --json --samples 20 --object-pose 2.5 0 0.75 0 0 0");
  EXPECT_EQ(r.code, 3) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "no_palm_pose");
  const json& c = j["rejections"]["palm_pose_causes"];
  EXPECT_GT(c["arm_ik"].get<int>(), 0);
  EXPECT_GT(c["closest_ik_residual"].get<double>(), 1.0);
  EXPECT_EQ(c["touching_face"].get<int>() + c["containment"].get<int>() + c["arm_ik"].get<int>() +
      c["collision"].get<int>(),
    static_cast<int>(j["palm_candidates"].size()));
  const std::string why = j["why"];
  EXPECT_NE(why.find("style 229"), std::string::npos) << why;
  // The closest IK miss is named: recomputed here from the candidates' own reasons ("arm IK has
  // no solution (position error X m)"), the smallest X and where its pose is.
  double smallest = std::numeric_limits<double>::infinity();
  const std::string prefix = "arm IK has no solution (position error ";
  for (const json& p : j["palm_candidates"])
  {
    const std::string reason = p["reason"];
    if (reason.rfind(prefix, 0) == 0)
      smallest = std::min(smallest, std::stod(reason.substr(prefix.size())));
  }
  const json& miss = c["closest_ik"];
  ASSERT_TRUE(miss.is_object()) << c.dump();
  const json& named = j["palm_candidates"][miss["candidate"].get<std::size_t>()];
  const std::string namedReason = named["reason"];
  ASSERT_EQ(namedReason.rfind(prefix, 0), 0u) << namedReason;
  EXPECT_EQ(std::stod(namedReason.substr(prefix.size())), smallest);
  // The reasons carry two significant digits.
  EXPECT_NEAR(miss["residual"].get<double>(), smallest, 0.03 * smallest);
  for (const json& p : j["palm_candidates"])
    if (p["reason"].get<std::string>().rfind(prefix, 0) == 0)
      EXPECT_GE(std::stod(p["reason"].get<std::string>().substr(prefix.size())),
        std::stod(namedReason.substr(prefix.size())));
  EXPECT_EQ(miss["residual"], c["closest_ik_residual"]);
  const char* faces[] = { "+x", "-x", "+y", "-y", "+z", "-z" };
  EXPECT_EQ(miss["face"], faces[named["face"].get<int>()]);
  EXPECT_EQ(miss["rotation"], named["rotation"]);
  EXPECT_EQ(miss["variant"], named["variant"]);
  EXPECT_EQ(miss["ocp"], named["ocp"]);
  EXPECT_EQ(miss["style"], named["style"]);
  const std::string where = "the closest arm IK miss is the palm pose on face " +
    miss["face"].get<std::string>() + " of OCP " + std::to_string(miss["ocp"].get<int>()) +
    " (rotation " + std::to_string(miss["rotation"].get<int>()) + ", " +
    miss["variant"].get<std::string>() + "): the IK's best posture leaves the palm ";
  EXPECT_NE(why.find(where), std::string::npos) << why;
  // The vase's neck (0.22 x 0.067 x 0.067 m) does not fit 229's GRC (0.5 x 0.07 x 0.07 m) where
  // a quarter turn or the tilted variant puts more than 0.07 m along a short edge: the closest
  // miss names such an edge.
  ASSERT_GT(c["containment"].get<int>(), 0);
  const double grcEdge = c["closest_containment"]["grc_edge"];
  const double ocpExtent = c["closest_containment"]["ocp_extent"];
  EXPECT_EQ(grcEdge, 0.07);
  EXPECT_GT(ocpExtent, grcEdge);
  EXPECT_NE(why.find("the closest containment miss needs a GRC edge > 0."), std::string::npos)
    << why;
  EXPECT_NE(why.find(" m (the OCP's extent), the GRC has 0.07 m"), std::string::npos) << why;
  // The text form says the same.
  const CliRun t = run("plan --samples 20 --object-pose 2.5 0 0.75 0 0 0");
  EXPECT_NE(t.out.find("why: " + why), std::string::npos) << t.out;
  // A found grasp has no "why".
  const CliRun ok = run("plan --json --samples 20");
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_FALSE(json::parse(ok.out).contains("why"));
}

TEST(CliPlan, ThePlanSaysWhereTheObjectIs)
{
  const CliRun r = run("plan --json --samples 5");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  // The default scene's vase: pose {position: [0.45, -0.28, 0.75], rpy: [0, 0, 0]}.
  ASSERT_TRUE(j.contains("object_pose"));
  EXPECT_NEAR(j["object_pose"]["position"][0].get<double>(), 0.45, 1e-12);
  EXPECT_NEAR(j["object_pose"]["position"][1].get<double>(), -0.28, 1e-12);
  EXPECT_NEAR(j["object_pose"]["position"][2].get<double>(), 0.75, 1e-12);
  EXPECT_EQ(j["object_pose"]["quaternion_wxyz"][0].get<double>(), 1.0);
}

TEST(CliInfo, AHandFileAloneBringsTheRobotItNames)
{
  // A copy of the built-in robot under another name, and the built-in hand file naming it: with
  // --hand alone the robot is the hand file's, and the default scene's table and vase stay.
  std::ifstream urdfIn(resources() + "/robots/graspbox_arm_hand/arm_hand.urdf");
  std::string urdf((std::istreambuf_iterator<char>(urdfIn)), std::istreambuf_iterator<char>());
  urdf.replace(urdf.find("<robot name=\"graspbox_arm_hand\">"),
    std::string("<robot name=\"graspbox_arm_hand\">").size(), "<robot name=\"my_copy\">");
  write("own_robot/copy.urdf", urdf);
  std::ifstream handIn(resources() + "/robots/graspbox_arm_hand/hand.yaml");
  std::string hand((std::istreambuf_iterator<char>(handIn)), std::istreambuf_iterator<char>());
  hand.replace(hand.find("robot: arm_hand.urdf"), std::string("robot: arm_hand.urdf").size(),
    "robot: copy.urdf");
  const std::string handFile = write("own_robot/hand.yaml", hand);
  const CliRun r = run("info --json --hand " + handFile);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["robot"]["name"], "my_copy");
  EXPECT_EQ(j["hand_file"], handFile);
  EXPECT_EQ(j["object"]["name"], "vase");
  EXPECT_EQ(j["dof"], 24);
}

TEST(CliInfo, BrokenStlFixturesNeverCrash)
{
  if (shared().empty())
    GTEST_SKIP() << "no ../shared on this machine";
  for (const auto& e : fs::directory_iterator(shared() + "/models/meshes/stl-models/broken"))
  {
    const CliRun r = run("info --json --mass 0.1 --object \"" + e.path().string() + "\"");
    EXPECT_TRUE(r.code == 0 || r.code == 1) << e.path() << " exit " << r.code;
    if (r.code == 1)
      EXPECT_NE(r.err.find(e.path().filename().string()), std::string::npos) << r.err;
    else
      EXPECT_EQ(r.out.find("nan"), std::string::npos) << e.path();
  }
}

TEST(CliBadInput, MissingFile)
{
  expectOneLineError(run("info --robot /nonexistent/robot.urdf"), "/nonexistent/robot.urdf", "");
  expectOneLineError(
    run("info --object /nonexistent/thing.stl --mass 1"), "/nonexistent/thing.stl", "");
}

TEST(CliBadInput, MalformedXml)
{
  const std::string f = write("malformed.urdf", "<robot name=\"x\"><link name=\"a\">");
  expectOneLineError(run("info --robot " + f), f, "");
}

TEST(CliBadInput, UrdfNamingAMissingMesh)
{
  const std::string f = write("missing_mesh.urdf",
    R"(<robot name="r"><link name="a"><visual><geometry><mesh filename="nothere.stl"/></geometry></visual></link></robot>)");
  expectOneLineError(run("info --robot " + f), "nothere.stl", "");
}

TEST(CliBadInput, MeshAssimpCannotRead)
{
  const std::string f = write("garbage.stl", "this is not an STL file at all\n\x01\x02");
  expectOneLineError(run("info --object " + f + " --mass 1"), f, "");
}

TEST(CliBadInput, EmptyMesh)
{
  const std::string f = write("empty.obj", "# nothing\n");
  expectOneLineError(run("info --object " + f + " --mass 1"), f, "");
}

TEST(CliBadInput, FlatMeshWhereASolidIsNeeded)
{
  const std::string f = write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  const CliRun r = run("info --object " + f + " --mass 1");
  expectOneLineError(r, "flat.obj", "");
}

TEST(CliBadInput, NanCoordinates)
{
  const std::string f = write(
    "bad_coords.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n");
  expectOneLineError(run("info --object " + f + " --mass 1"), f, "");
}

TEST(CliBadInput, HandFileNamingAJointTheUrdfLacks)
{
  const std::string urdf = write("one.urdf", kBoxUrdf);
  const std::string hand = write("bad_hand.yaml",
    "graspbox_hand: 1\nrobot: one.urdf\npalm_link: b\narm: {base_link: a, joints: [nojoint], "
    "wrist_joints: []}\n"
    "fingers: []\nopen_posture: {}\nstyles: []\n");
  const CliRun r = run("info --robot " + urdf + " --hand " + hand);
  expectOneLineError(r, "bad_hand.yaml", "nojoint");
}

TEST(CliBadInput, ZeroAndNegativeMass)
{
  const std::string box = resources() + "/objects/box.stl";
  for (const char* m : { "0", "-1" })
  {
    const CliRun r = run(std::string("info --object ") + box + " --mass " + m);
    EXPECT_EQ(r.code, 1) << m;
    EXPECT_NE(r.err.find("mass"), std::string::npos) << r.err;
  }
}

TEST(CliBadInput, UnknownOptionIsAUsageError)
{
  EXPECT_EQ(run("info --frobnicate").code, 2);
  EXPECT_EQ(run("").code, 2);
}

TEST(CliClosure, ContactsFileGivesTheDocumentedKeys)
{
  // Four contacts around a 0.1 m cube's vertical faces, pushing inwards, mu 0.5.
  const std::string f = write("contacts.json", R"({"contacts": [
    {"position": [0.05, 0, 0], "normal": [-1, 0, 0]}, {"position": [-0.05, 0, 0], "normal": [1, 0, 0]},
    {"position": [0, 0.05, 0.02], "normal": [0, -1, 0]}, {"position": [0, -0.05, -0.02], "normal": [0, 1, 0]}],
    "mass": 0.2})");
  const CliRun r = run("closure --json --contacts " + f);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* k : { "ellipsoid", "force_closure", "holds", "epsilon", "timing_ms" })
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(j["force_closure"].get<bool>());
  EXPECT_TRUE(j["holds"].get<bool>());
  EXPECT_GT(j["epsilon"].get<double>(), 0.0);
  const std::string one =
    write("one_contact.json", R"({"contacts": [{"position": [0,0,0], "normal": [0,0,1]}]})");
  const CliRun r1 = run("closure --json --contacts " + one);
  ASSERT_EQ(r1.code, 0);
  EXPECT_FALSE(json::parse(r1.out)["force_closure"].get<bool>());
  expectOneLineError(
    run("closure --contacts " + write("bad.json", "{\"contacts\": [")), "bad.json", "");
}

namespace
{
void dropTiming(json& j)
{
  if (j.is_object())
  {
    j.erase("timing_ms");
    for (auto& [k, v] : j.items())
      dropTiming(v);
  }
  else if (j.is_array())
    for (auto& v : j)
      dropTiming(v);
}
} // namespace

TEST(CliPlan, JsonHasTheDocumentedKeysAndIsDeterministic)
{
  const CliRun a = run("plan --json --samples 20 --seed 3");
  ASSERT_TRUE(a.code == 0 || a.code == 3) << a.err;
  json ja = json::parse(a.out);
  for (const char* k : { "found", "selected_style", "styles", "ocps", "contacts", "ellipsoid",
         "force_closure", "holds", "epsilon", "rejections", "timing_ms" })
    EXPECT_TRUE(ja.contains(k)) << k;
  EXPECT_EQ(ja["selected_style"]["id"], 229);
  EXPECT_EQ(ja["styles"].size(), 6u);
  for (const char* k : { "style", "ik", "finger_contact", "collision", "ellipsoid", "qhull" })
    EXPECT_TRUE(ja["rejections"].contains(k)) << k;
  EXPECT_EQ(a.code == 0, ja["found"].get<bool>());
  const CliRun b = run("plan --json --samples 20 --seed 3");
  json jb = json::parse(b.out);
  dropTiming(ja);
  dropTiming(jb);
  EXPECT_EQ(ja.dump(), jb.dump());
}

TEST(CliPlan, TraceFileIsWritten)
{
  const fs::path trace = scratch() / "trace.json";
  const CliRun r = run("plan --samples 5 --trace " + trace.string());
  ASSERT_TRUE(r.code == 0 || r.code == 3) << r.err;
  std::ifstream in(trace);
  const json t = json::parse(in);
  ASSERT_TRUE(t["events"].is_array());
  EXPECT_EQ(t["events"][0]["stage"], "style");
}

TEST(CliPlan, UnknownStyleIsAnError)
{
  const CliRun r = run("plan --style 999");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("999"), std::string::npos);
}

// ---- path ----

TEST(CliPath, DefaultSceneGivesTheDocumentedJsonFromStartToTheGrasp)
{
  const CliRun r = run("path --json --seed 1 --time 600");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* k : { "found", "planner", "segments", "trajectory", "roadmap", "timing_ms" })
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(j["found"].get<bool>());
  ASSERT_EQ(j["segments"].size(), 3u);
  EXPECT_EQ(j["segments"][0]["name"], "approach");
  EXPECT_EQ(j["segments"][1]["name"], "translate");
  EXPECT_EQ(j["segments"][2]["name"], "close");
  EXPECT_GT(j["segments"][1]["waypoints"].get<int>(), 1);
  EXPECT_TRUE(j["roadmap"]["vertices"].is_array() && j["roadmap"]["edges"].is_array());
  EXPECT_GT(j["timing_ms"]["total"].get<double>(), 0.0);
  const json& traj = j["trajectory"];
  ASSERT_GT(traj.size(), 2u);
  EXPECT_EQ(traj[0]["t"].get<double>(), 0.0);
  // Starts at the scene's initial posture (every joint 0 in the default scene) ...
  for (const auto& [joint, value] : traj[0]["q"].items())
    EXPECT_EQ(value.get<double>(), 0.0) << joint;
  // ... ends at the final posture the grasp planner reports for the same seed ...
  const CliRun p = run("plan --json --seed 1");
  ASSERT_EQ(p.code, 0) << p.err;
  const json plan = json::parse(p.out);
  const json& last = traj.back()["q"];
  for (const auto& [joint, value] : plan["joints"].items())
    EXPECT_NEAR(last.at(joint).get<double>(), value.get<double>(), 1e-9) << joint;
  // ... and time increases along it.
  for (std::size_t k = 1; k < traj.size(); ++k)
    EXPECT_GT(traj[k]["t"].get<double>(), traj[k - 1]["t"].get<double>());
}

TEST(CliPath, ReadsAGraspFileAndWritesTheTrajectoryCsv)
{
  const CliRun p = run("plan --json --seed 2");
  ASSERT_EQ(p.code, 0) << p.err;
  const std::string grasp = write("grasp2.json", p.out);
  const fs::path csv = scratch() / "trajectory.csv";
  const CliRun r = run("path --grasp " + grasp + " --planner rrtconnect --time 600 --trajectory " +
    csv.string() + " --scene " + resources() + "/scenes/table_edge.scene.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("segment close"), std::string::npos) << r.out;
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,", 0), 0u) << header;
  // 24 movable joints after the time column.
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 24) << header;
  int rows = 0;
  while (std::getline(in, line))
    ++rows;
  EXPECT_GT(rows, 2);
}

TEST(CliPath, StartInCollisionAndBadOptionsAreClearErrors)
{
  // A start posture with the arm raised 0.8 rad forward, the hand in the table top.
  const std::string scene = write("start_in_table.scene.yaml",
    "graspbox_scene: 1\nrobot: " + resources() + "/robots/graspbox_arm_hand/arm_hand.urdf\nhand: " +
      resources() + "/robots/graspbox_arm_hand/hand.yaml\nenvironment: [" + resources() +
      "/scenes/table.urdf]\nobject: " + resources() +
      "/objects/vase.object.yaml\ninitial_posture: {r_shoulder_pitch: -0.8}\n");
  const CliRun r = run("path --start " + scene);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("invalid_start"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("table"), std::string::npos) << r.err;
  EXPECT_EQ(run("path --planner bogus").code, 2);
  EXPECT_EQ(run("path --time -1").code, 2);
}

TEST(CliBatch, WritesOneLinePerPairResumesAndSummarises)
{
  const fs::path out = scratch() / "set.jsonl";
  fs::remove(out);
  const std::string vase = resources() + "/objects/vase.object.yaml";
  const std::string args = "batch --objects " + vase + " /no/such.stl --seeds 1 2 --samples 30 " +
    "--time 900000 --threads 2 --out " + out.string();
  const CliRun r = run(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("4 plans written, 0 already in"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("total: 2 objects, 2 plans"), std::string::npos) << r.out;
  std::ifstream in(out);
  std::vector<nlohmann::json> lines;
  for (std::string l; std::getline(in, l);)
    lines.push_back(nlohmann::json::parse(l));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0]["object"], vase);
  EXPECT_EQ(lines[1]["seed"], 2);
  EXPECT_TRUE(lines[0]["plan"].contains("found"));
  EXPECT_FALSE(lines[0]["plan"].contains("timing_ms"));
  EXPECT_EQ(lines[2]["error"], "/no/such.stl: no such file");
  const CliRun again = run(args);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("0 plans written, 4 already in"), std::string::npos) << again.out;
  const CliRun bad = run("batch --objects " + vase + " --seeds 1 --out " +
    write("notes.jsonl", "hello\n"));
  expectOneLineError(bad, "notes.jsonl", "line 1 is not a batch line");
}

TEST(CliExport, PlanAndBatchFilesBecomeMoveItGraspYaml)
{
  const CliRun p = run("plan --json --seed 1 --samples 40 --time 900000");
  ASSERT_EQ(p.code, 0) << p.err;
  const std::string plan = write("export_plan.json", p.out);
  const fs::path yaml = scratch() / "grasps.yaml";
  const CliRun r = run("export --plan " + plan + " --format moveit --frame object --object-frame "
    "vase --ros 1 --out " + yaml.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("1 grasps exported"), std::string::npos) << r.err;
  std::ifstream in(yaml);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("- id: \"grasp-0\"", 0), 0u) << text.substr(0, 200);
  EXPECT_NE(text.find("frame_id: \"vase\""), std::string::npos);
  EXPECT_NE(text.find("nsecs: 500000000"), std::string::npos);
  const CliRun none = run("export --plan " + write("noplan.json", "{\"found\": false}"));
  expectOneLineError(none, "noplan.json", "the plan found no grasp");
  const CliRun both = run("export");
  EXPECT_EQ(both.code, 1) << both.err;
  EXPECT_NE(both.err.find("--plan FILE or --batch FILE"), std::string::npos) << both.err;
}
