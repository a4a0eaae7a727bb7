// Hostile input files: every loader refuses them with a one-line LoadError naming the file and the
// fault, before it allocates what the file asks for; files just under a limit still load. The
// fixtures are built here: counts far beyond the file, deep nesting, alias and instancing bombs,
// cycles, and files over the size limits (sparse, so they take no disk).
#include "TestSupport.h"
#include "io/ContactsFile.h"
#include "io/HandFile.h"
#include "io/InputLimits.h"
#include "io/JsonBounds.h"
#include "io/MeshLoader.h"
#include "io/MeshPrescan.h"
#include "io/ObjectLoader.h"
#include "io/ScenarioFile.h"
#include "io/SceneFile.h"
#include "io/UrdfLoader.h"
#include "io/XmlBounds.h"
#include "io/YamlBounds.h"
#include "model/RobotModel.h"
#include "util/Error.h"

#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <functional>
#include <gtest/gtest.h>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace graspbox;
using graspbox::test::TempDir;

namespace
{

std::string repeat(const std::string& s, std::size_t n)
{
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i)
    out += s;
  return out;
}

std::string le32(std::uint32_t v)
{
  std::string s(4, '\0');
  std::memcpy(s.data(), &v, 4);
  return s;
}

// A file of `bytes` bytes that starts with `head` and is a hole after it (no disk used).
std::string sparseFile(
  const TempDir& dir, const std::string& name, const std::string& head, std::uint64_t bytes)
{
  const std::string path = dir.write(name, head);
  EXPECT_EQ(::truncate(path.c_str(), static_cast<off_t>(bytes)), 0) << std::strerror(errno);
  return path;
}

std::string binaryStlHeader(std::uint32_t triangles)
{
  return std::string(80, ' ') + le32(triangles);
}

std::string triangleObj(std::size_t triangles)
{
  std::string s = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (std::size_t i = 0; i < triangles; ++i)
    s += "f 1 2 3\n";
  return s;
}

const char* const kDaeHead =
  R"(<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">)";

std::string daeGeometry(const std::string& trianglesCount)
{
  return R"(<library_geometries><geometry id="g"><mesh><source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array><technique_common><accessor source="#pa" count="3" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source><vertices id="v"><input semantic="POSITION" source="#p"/></vertices><triangles count=")" +
    trianglesCount +
    R"("><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles></mesh></geometry></library_geometries>)";
}

// A glTF with one triangle in an embedded buffer; `accessorCount` and `nodes` are spliced in.
std::string gltf(const std::string& accessorCount, const std::string& nodes)
{
  // 36 bytes: three float vectors (0,0,0) (1,0,0) (0,1,0), base64.
  const std::string data = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";
  return R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,)" +
    data +
    R"("}], "bufferViews": [{"buffer": 0, "byteLength": 36}], "accessors": [{"bufferView": 0, "componentType": 5126, "count": )" +
    accessorCount +
    R"(, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": )" +
    nodes + R"(, "scenes": [{"nodes": [0]}], "scene": 0})";
}

std::string urdfWithMesh(const std::string& mesh, const std::string& scale = "1 1 1")
{
  return R"(<robot name="r"><link name="a"><visual><geometry><mesh filename=")" + mesh +
    R"(" scale=")" + scale + R"("/></geometry></visual></link></robot>)";
}

// A YAML alias bomb: level k is a list of ten aliases of level k - 1 (10^levels nodes).
std::string yamlAliasBomb(int levels)
{
  std::string s = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= levels; ++k)
  {
    const std::string prev = "*l" + std::to_string(k - 1);
    s += "l" + std::to_string(k) + ": &l" + std::to_string(k) + " [" + prev;
    for (int i = 1; i < 10; ++i)
      s += ", " + prev;
    s += "]\n";
  }
  return s;
}

struct Hostile
{
  std::string name;
  std::string file;               // the FILE the error must name
  std::function<void()> load;     // must throw LoadError
  std::vector<std::string> fault; // substrings of the fault
};

// The mesh fixtures, written into `dir`, appended to h.
void meshFixtures(const TempDir& dir, std::vector<Hostile>& h)
{
  auto mesh = [&](const std::string& name, const std::string& path, std::vector<std::string> fault)
  {
    h.push_back({ name, path, [path] { loadMesh(path); }, std::move(fault) });
  };

  // --- meshes: counts beyond the file
  mesh("binary STL count",
    dir.write("count.stl", binaryStlHeader(4000000000u) + std::string(216, '\0')),
    { "binary STL header claims 4000000000 triangles", "has 300 bytes" });
  mesh("ASCII PLY count",
    dir.write("count.ply",
      "ply\nformat ascii 1.0\nelement vertex 350000000000\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
    { "ASCII PLY header claims 350000000000 vertex elements" });
  mesh("binary PLY count",
    dir.write("countb.ply",
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4000000000\nproperty list uchar int vertex_indices\n"
      "end_header\n" +
        std::string(36 + 13, '\0')),
    { "binary PLY header claims 4000000000 face elements" });
  mesh("PLY side element",
    dir.write("side.ply",
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement junk 200000\nproperty uchar j\nend_header\n" +
        std::string(36 + 200000, '\0')),
    { "element 'junk' has 200000 instances" });
  mesh("OFF count", dir.write("count.off", "OFF\n350000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
    { "OFF header claims 350000000 vertices and 1 faces" });
  mesh("Collada count",
    dir.write("count.dae",
      std::string(kDaeHead) +
        daeGeometry("1").replace(daeGeometry("1").find("count=\"9\""), 9, "count=\"3500000000\"") +
        "</COLLADA>"),
    { "Collada <float_array> claims count 3500000000" });
  {
    // Instancing bomb: node k instances node k - 1 ten times; node 0 holds a geometry that claims
    // 100 triangles: 10^5 * 100 triangles in 111,111 nodes.
    std::string nodes = "<library_nodes><node id=\"n0\"><instance_geometry url=\"#g\"/></node>";
    for (int k = 1; k <= 5; ++k)
      nodes += "<node id=\"n" + std::to_string(k) + "\">" +
        repeat("<instance_node url=\"#n" + std::to_string(k - 1) + "\"/>", 10) + "</node>";
    nodes += "</library_nodes>";
    mesh("Collada instancing",
      dir.write("instances.dae",
        std::string(kDaeHead) + daeGeometry("100") + nodes +
          "<library_visual_scenes><visual_scene id=\"s\"><node><instance_node url=\"#n5\"/>"
          "</node></visual_scene></library_visual_scenes><scene><instance_visual_scene "
          "url=\"#s\"/></scene></COLLADA>"),
      { "more than 5000000 triangles" });
  }
  mesh("Collada cycle",
    dir.write("cycle.dae",
      std::string(kDaeHead) + daeGeometry("1") +
        "<library_visual_scenes><visual_scene id=\"s\"><node id=\"a\"><instance_geometry "
        "url=\"#g\"/><node id=\"b\"><instance_node url=\"#a\"/></node></node></visual_scene>"
        "</library_visual_scenes><scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>"),
    { "cycle" });
  mesh("Collada depth",
    dir.write("deep.dae",
      std::string(kDaeHead) + "<library_visual_scenes><visual_scene id=\"s\">" +
        repeat("<node>", 100000) + repeat("</node>", 100000) +
        "</visual_scene></library_visual_scenes></COLLADA>"),
    { "nested deeper than 100 levels", "maxXmlDepth" });
  mesh("glTF accessor", dir.write("accessor.gltf", gltf("3000000000", "[{\"mesh\": 0}]")),
    { "accessor 0 claims 3000000000 elements", "buffer view has 36 bytes" });
  mesh("glTF node cycle",
    dir.write("cycle.gltf", gltf("3", "[{\"mesh\": 0, \"children\": [1]}, {\"children\": [0]}]")),
    { "is its own ancestor" });
  mesh("GLB length",
    dir.write(
      "length.glb", "glTF" + le32(2) + le32(4000000000u) + le32(2) + le32(0x4E4F534A) + "{}"),
    { "binary header claims 4000000000 bytes but the file has 22 bytes" });
  mesh("OBJ size", sparseFile(dir, "big.obj", "v 0 0 0\n", 300ull << 20),
    { "the mesh file is 314572800 bytes", "maxMeshFileBytes" });
  mesh("unsupported format", dir.write("x.fbx", "Kaydara FBX Binary  \0"),
    { "unsupported mesh format '.fbx' (supported: stl, obj, ply, off, dae, gltf, glb)" });
  mesh("content of another format", dir.write("x.3ds", "MM\x10\0\0\0"),
    { "unsupported mesh format '.3ds'" });

}

// The URDF and hand-file fixtures.
void robotFixtures(const TempDir& dir, std::vector<Hostile>& h)
{
  auto urdf = [&](const std::string& name, const std::string& path, std::vector<std::string> fault)
  {
    h.push_back({ name, path, [path] { loadUrdf(path); }, std::move(fault) });
  };
  urdf("URDF depth",
    dir.write("deep.urdf",
      "<robot name=\"r\"><link name=\"a\">" + repeat("<x>", 200000) + repeat("</x>", 200000) +
        "</link></robot>"),
    { "XML elements nested deeper than 100 levels" });
  urdf("URDF elements",
    dir.write(
      "wide.urdf", "<robot name=\"r\"><link name=\"a\"/>" + repeat("<x/>", 200001) + "</robot>"),
    { "more than 200000 XML elements" });
  urdf("URDF joint cycle",
    dir.write("cycle.urdf",
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j1\" type=\"fixed\">"
      "<parent link=\"a\"/><child link=\"b\"/></joint><joint name=\"j2\" type=\"fixed\"><parent "
      "link=\"b\"/><child link=\"a\"/></joint></robot>"),
    { "not a valid tree" });
  urdf("URDF own parent",
    dir.write("self.urdf",
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"fixed\">"
      "<parent link=\"a\"/><child link=\"a\"/></joint><joint name=\"k\" type=\"fixed\"><parent "
      "link=\"a\"/><child link=\"b\"/></joint></robot>"),
    { "not a valid tree" });
  urdf("URDF two parents",
    dir.write("twoparents.urdf",
      "<robot name=\"r\"><link name=\"r0\"/><link name=\"a\"/><link name=\"b\"/><joint name=\"j0\" "
      "type=\"fixed\"><parent link=\"r0\"/><child link=\"a\"/></joint><joint name=\"j1\" "
      "type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint><joint name=\"j2\" "
      "type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint></robot>"),
    { "child of two joints" });
  urdf("URDF hostile mesh", dir.write("mesh.urdf", urdfWithMesh("count.stl")),
    { "link 'a' visual: mesh", "binary STL header claims 4000000000 triangles" });
  {
    // One 4 M triangle binary STL (a sparse file: its header and size agree) at three scales.
    sparseFile(dir, "big4m.stl", binaryStlHeader(4000000), 84 + 50ull * 4000000);
    std::string links;
    for (int i = 0; i < 3; ++i)
      links += "<link name=\"l" + std::to_string(i) +
        "\"><visual><geometry><mesh filename=\"big4m.stl\" scale=\"" + std::to_string(i + 1) +
        " 1 1\"/></geometry></visual></link>";
    std::string joints;
    for (int i = 1; i < 3; ++i)
      joints += "<joint name=\"j" + std::to_string(i) +
        "\" type=\"fixed\"><parent link=\"l0\"/>"
        "<child link=\"l" +
        std::to_string(i) + "\"/></joint>";
    urdf("URDF mesh budget",
      dir.write("budget.urdf", "<robot name=\"r\">" + links + joints + "</robot>"),
      { "more than 10000000 triangles in all its meshes", "maxRobotTriangles" });
  }
  urdf("URDF size", sparseFile(dir, "big.urdf", "<robot name=\"r\">", 17ull << 20),
    { "the URDF file is 17825792 bytes", "maxUrdfBytes" });

  // --- hand files (checked against a one-link robot: the refusals come first)
  static const RobotModel robot("r", { Link{ "a" } }, {});
  auto hand = [&](const std::string& name, const std::string& path, std::vector<std::string> fault)
  {
    h.push_back({ name, path, [path] { loadHandFile(path, robot); }, std::move(fault) });
  };
  hand("hand depth",
    dir.write("deep.hand.yaml",
      "graspbox_hand: 1\nfingers: " + repeat("[", 100000) + repeat("]", 100000) + "\n"),
    { "YAML nested up to 100001 levels", "maxYamlDepth" });
  hand("hand alias bomb", dir.write("bomb.hand.yaml", "graspbox_hand: 1\n" + yamlAliasBomb(7)),
    { "more than 1000000 YAML nodes with aliases expanded" });
  hand("hand recursive alias", dir.write("rec.hand.yaml", "graspbox_hand: 1\nfingers: &f [*f]\n"),
    { "an alias names the collection that contains it" });
  {
    std::string fingers =
      "graspbox_hand: 1\nrobot: r.urdf\npalm_link: a\narm: {base_link: a, joints: []}\nfingers:\n";
    for (int i = 0; i < 33; ++i)
      fingers +=
        "  - {name: f" + std::to_string(i) + ", joints: [], contact_links: a, closing_joint: j}\n";
    hand("hand fingers", dir.write("fingers.hand.yaml", fingers),
      { "fingers has 33 entries, more than the limit of 32", "maxFingers" });
  }
  hand("hand list",
    dir.write("list.hand.yaml",
      "graspbox_hand: 1\nrobot: r.urdf\npalm_link: a\narm: {base_link: a, joints: [" +
        repeat("j, ", 5000) + "j]}\n"),
    { "arm: joints has 5001 entries", "maxListItems" });
  hand("hand size", sparseFile(dir, "big.hand.yaml", "graspbox_hand: 1\n", 5ull << 20),
    { "the YAML file is 5242880 bytes", "maxYamlBytes" });

}

// The scene, object sidecar, contacts and scenario fixtures.
void textFixtures(const TempDir& dir, std::vector<Hostile>& h)
{
  // --- scene files
  auto scene = [&](const std::string& name, const std::string& path, std::vector<std::string> fault)
  {
    h.push_back({ name, path, [path] { loadSceneFile(path); }, std::move(fault) });
  };
  dir.write("robot.urdf", "<robot name=\"r\"><link name=\"a\"/></robot>");
  scene("scene depth",
    dir.write("deep.scene.yaml", "graspbox_scene: 1\nrobot:\n" + repeat("- ", 3000) + "x\n"),
    { "YAML nested up to", "maxYamlDepth" });
  scene("scene alias bomb", dir.write("bomb.scene.yaml", "graspbox_scene: 1\n" + yamlAliasBomb(7)),
    { "maxYamlNodes" });
  scene("scene environment",
    dir.write("env.scene.yaml",
      "graspbox_scene: 1\nrobot: robot.urdf\nenvironment: [" + repeat("robot.urdf, ", 5000) +
        "robot.urdf]\n"),
    { "'environment' has 5001 entries", "maxListItems" });

  // --- object sidecars
  auto object = [&](const std::string& name, const std::string& path,
                  std::vector<std::string> fault) {
    h.push_back({ name, path, [path] { loadObject(path); }, std::move(fault) });
  };
  object("sidecar depth",
    dir.write("deep.object.yaml",
      "graspbox_object: 1\nmesh: " + repeat("{a: ", 5000) + "x" + repeat("}", 5000) + "\n"),
    { "maxYamlDepth" });
  object("sidecar planes",
    dir.write("planes.object.yaml",
      "graspbox_object: 1\nmesh: count.stl\nmass: 1\nsplit_planes: [" +
        repeat("{normal: [0, 0, 1], offset: 0}, ", 5000) + "{normal: [0, 0, 1], offset: 0}]\n"),
    { "split_planes has 5001 entries", "maxListItems" });
  h.push_back({ "sidecar hostile mesh", dir.path("count.stl"),
    [p = dir.write("mesh.object.yaml", "graspbox_object: 1\nmesh: count.stl\nmass: 1\n")]
    { loadObject(p); },
    { "binary STL header claims 4000000000 triangles" } });
  object(
    "object size", dir.write("many.obj", triangleObj(5000001)), { "more than 5000000 triangles" });

  // --- contacts files
  auto contacts = [&](const std::string& name, const std::string& path,
                    std::vector<std::string> fault) {
    h.push_back({ name, path, [path] { loadContactsFile(path); }, std::move(fault) });
  };
  contacts("contacts depth",
    dir.write("deep.json", "{\"contacts\": " + repeat("[", 1000000) + repeat("]", 1000000) + "}"),
    { "JSON nested 1000001 levels deep", "maxJsonDepth" });
  contacts("contacts values",
    dir.write("values.json", "{\"contacts\": [" + repeat("0,", 3000000) + "0]}"),
    { "more than 2000000 JSON values", "maxJsonValues" });
  contacts("contacts list",
    dir.write("list.json",
      "{\"contacts\": [" + repeat("{\"position\": [0, 0, 0], \"normal\": [0, 0, 1]}, ", 4096) +
        "{\"position\": [0, 0, 0], \"normal\": [0, 0, 1]}]}"),
    { "\"contacts\" has 4097 entries", "maxListItems" });
  contacts("contacts size", sparseFile(dir, "big.json", "{", 17ull << 20),
    { "the JSON file is 17825792 bytes", "maxJsonBytes" });

  // --- scenarios
  h.push_back({ "scenario depth", dir.path("deep.scenario.yaml"),
    [p = dir.write("deep.scenario.yaml",
       "graspbox_scenario: 1\nsteps: " + repeat("[", 5000) + repeat("]", 5000) + "\n")]
    { loadScenarioFile(p); },
    { "maxYamlDepth" } });
  h.push_back({ "scenario steps", dir.path("steps.scenario.yaml"),
    [p = dir.write("steps.scenario.yaml",
       "graspbox_scenario: 1\nsteps:\n" + repeat("  - screenshot: a.png\n", 5000))]
    { loadScenarioFile(p); },
    { "'steps' has 5000 entries", "maxListItems" } });
}

// Every hostile fixture, written into `dir`. Shared by the refusal and the memory tests.
std::vector<Hostile> hostileFixtures(const TempDir& dir)
{
  std::vector<Hostile> h;
  meshFixtures(dir, h);
  robotFixtures(dir, h);
  textFixtures(dir, h);
  return h;
}

// "" when `load` throws a one-line LoadError naming `file` with every fault substring; else what
// went wrong.
std::string refusal(const Hostile& f)
{
  try
  {
    f.load();
    return "no error";
  }
  catch (const LoadError& e)
  {
    const std::string what = e.what();
    if (e.file() != f.file)
      return "names '" + e.file() + "', not '" + f.file + "': " + what;
    if (what.find('\n') != std::string::npos)
      return "more than one line: " + what;
    for (const std::string& s : f.fault)
      if (e.fault().find(s) == std::string::npos)
        return "fault without '" + s + "': " + what;
    return "";
  }
  catch (const std::exception& e)
  {
    return std::string("not a LoadError: ") + e.what();
  }
}

} // namespace

TEST(HostileFiles, EveryLoaderRefusesEveryFixtureWithTheFileAndTheFault)
{
  TempDir dir;
  graspbox::test::LogCapture quiet;
  const std::vector<Hostile> fixtures = hostileFixtures(dir);
  EXPECT_GE(fixtures.size(), 40u);
  for (const Hostile& f : fixtures)
    EXPECT_EQ(refusal(f), "") << f.name;
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define GRASPBOX_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define GRASPBOX_SANITIZED 1
#endif
#endif

TEST(HostileFiles, RefusingAnyFixtureTakesLessThan200MegabytesOfMemory)
{
#ifdef GRASPBOX_SANITIZED
  GTEST_SKIP() << "sanitizers reserve memory of their own";
#else
  TempDir dir;
  const std::vector<Hostile> fixtures = hostileFixtures(dir);
  for (const Hostile& f : fixtures)
  {
    int out[2];
    ASSERT_EQ(::pipe(out), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0)
    {
      // The child: peak resident memory before and after the refusal, in KiB. Address space is
      // capped 1 GiB above the present one so that a regression fails here instead of swapping,
      // and a generous alarm turns a hang into a failure that says so.
      ::close(out[0]);
      graspbox::test::LogCapture quiet;
      rusage before{}, after{};
      ::getrusage(RUSAGE_SELF, &before);
      long pages = 0;
      if (FILE* statm = std::fopen("/proc/self/statm", "r"))
      {
        if (std::fscanf(statm, "%ld", &pages) != 1)
          pages = 0;
        std::fclose(statm);
      }
      const rlim_t cap = static_cast<rlim_t>(pages) * ::sysconf(_SC_PAGESIZE) + (1ull << 30);
      const rlimit limit{ cap, cap };
      ::setrlimit(RLIMIT_AS, &limit);
      ::alarm(120);
      const std::string result = refusal(f);
      ::getrusage(RUSAGE_SELF, &after);
      std::ostringstream msg;
      msg << (after.ru_maxrss - before.ru_maxrss) << " " << result;
      const std::string text = msg.str();
      (void)!::write(out[1], text.data(), text.size());
      ::_exit(0);
    }
    ::close(out[1]);
    std::string reply;
    char buf[512];
    for (ssize_t n; (n = ::read(out[0], buf, sizeof buf)) > 0;)
      reply.append(buf, static_cast<std::size_t>(n));
    ::close(out[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << f.name << ": the child died (signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0)
      << "; 14 is the 120 s safety alarm)";
    std::istringstream in(reply);
    long kib = -1;
    in >> kib;
    std::string result;
    std::getline(in, result);
    EXPECT_EQ(result, " ") << f.name;
    EXPECT_GE(kib, 0) << f.name;
    EXPECT_LT(kib, 200 * 1024) << f.name << ": " << kib << " KiB more at the peak";
  }
#endif
}

TEST(HostileFiles, TriangleLimitIsConfigurableAndAFileAtTheLimitLoads)
{
  TempDir dir;
  graspbox::test::LogCapture quiet;
  // A closed tetrahedron, 4 triangles, in OBJ, binary STL and ASCII PLY.
  const std::string obj = dir.write(
    "tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string ply = dir.write("tet.ply",
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float "
    "z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
    "0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  MeshLoadOptions atLimit;
  atLimit.limits.maxTriangles = 4;
  MeshLoadOptions below = atLimit;
  below.limits.maxTriangles = 3;
  for (const std::string& f : { obj, ply })
  {
    EXPECT_EQ(loadMesh(f, atLimit).triangleCount(), 4u) << f;
    try
    {
      loadMesh(f, below);
      ADD_FAILURE() << f << " loaded with a limit of 3 triangles";
    }
    catch (const LoadError& e)
    {
      EXPECT_NE(
        e.fault().find("more than 3 triangles (InputLimits::maxTriangles)"), std::string::npos)
        << e.what();
    }
  }
  // The object loader passes its limits on.
  ObjectLoadOptions oo;
  oo.mass = 1.0;
  oo.limits.maxTriangles = 3;
  EXPECT_THROW(loadObject(obj, oo), LoadError);
  oo.limits.maxTriangles = 4;
  EXPECT_EQ(loadObject(obj, oo).mesh.triangleCount(), 4u);
}

TEST(HostileFiles, DefaultLimitsAdmitA5MillionTriangleBinaryStl)
{
  TempDir dir;
  // Sparse files whose header and size agree: the pre-scan reads only the header.
  const std::string at = sparseFile(dir, "at.stl", binaryStlHeader(5000000), 84 + 50ull * 5000000);
  const MeshPrescan p = prescanMesh(at, InputLimits{});
  EXPECT_EQ(p.format, "binary STL");
  EXPECT_EQ(p.triangles, 5000000u);
  EXPECT_EQ(p.bytes, 84 + 50ull * 5000000);
  const std::string over =
    sparseFile(dir, "over.stl", binaryStlHeader(5000001), 84 + 50ull * 5000001);
  try
  {
    prescanMesh(over, InputLimits{});
    ADD_FAILURE() << "5,000,001 triangles passed";
  }
  catch (const LoadError& e)
  {
    EXPECT_NE(e.fault().find("more than 5000000 triangles"), std::string::npos) << e.what();
  }
}

TEST(HostileFiles, NestingBoundsAreExactOnPlainDocumentsAndAdmitTheLimit)
{
  // Hand-counted depths of small documents.
  EXPECT_EQ(yamlNestingBound("a: 1\n"), 1);
  EXPECT_EQ(yamlNestingBound("a:\n  b:\n    c: 1\n"), 3);
  EXPECT_EQ(yamlNestingBound("a: [1, [2, 3]]\n"), 3);
  EXPECT_EQ(yamlNestingBound("- - - x\n"), 4);
  // Brackets in quotes, comments and block scalars are text.
  EXPECT_EQ(yamlNestingBound("a: '[[[['\nb: \"{{\" # [[[\nc: |\n  [[[[\n  {{{{\n"), 1);
  // A plain scalar with a bracket inside is not a flow collection.
  EXPECT_EQ(yamlNestingBound("a: x[1\n"), 1);
  InputLimits limits;
  const int d = limits.maxYamlDepth - 1; // the top-level map is one level
  const std::string atLimit = "a: " + repeat("[", d) + repeat("]", d) + "\n";
  EXPECT_EQ(yamlNestingBound(atLimit), limits.maxYamlDepth);
  EXPECT_NO_THROW(checkYamlText(atLimit, "at.yaml", limits));
  const std::string over = "a: " + repeat("[", d + 1) + repeat("]", d + 1) + "\n";
  EXPECT_THROW(checkYamlText(over, "over.yaml", limits), LoadError);
  // Aliases: 10^5 nodes pass, 10^6 + 1 do not (with the default of 1,000,000).
  EXPECT_NO_THROW(checkYamlText(yamlAliasBomb(4), "ok.yaml", limits));
  EXPECT_THROW(checkYamlText(yamlAliasBomb(6), "bomb.yaml", limits), LoadError);

  EXPECT_EQ(jsonShape(R"({"a": [1, [2, "]]]"]]})").depth, 3);
  const std::string json = repeat("[", limits.maxJsonDepth) + repeat("]", limits.maxJsonDepth);
  EXPECT_NO_THROW(checkJsonText(json, "at.json", limits));
  EXPECT_THROW(checkJsonText("[" + json + "]", "over.json", limits), LoadError);

  const std::string xml = repeat("<a>", limits.maxXmlDepth) + repeat("</a>", limits.maxXmlDepth);
  EXPECT_NO_THROW(checkXmlText(xml, "at.xml", limits));
  EXPECT_THROW(checkXmlText("<b>" + xml + "</b>", "over.xml", limits), LoadError);
  // Comments, CDATA and quoted '>' do not open elements.
  XmlScanner scanner("x.xml", 2, 100);
  const std::string text =
    R"(<?xml version="1.0"?><!-- <a><a><a> --><r x="<a>"><![CDATA[<a><a>]]><b/></r>)";
  scanner.feed(text.data(), text.size());
  EXPECT_EQ(scanner.elements(), 2u);
  EXPECT_EQ(scanner.maxDepthSeen(), 2);
}

TEST(HostileFiles, LegitimateFilesOfEveryKindStillLoad)
{
  graspbox::test::LogCapture quiet;
  const std::string res = graspbox::test::resources();
  const RobotModel robot = loadUrdf(res + "/robots/graspbox_arm_hand/arm_hand.urdf");
  EXPECT_GT(robot.links().size(), 10u);
  EXPECT_FALSE(loadHandFile(res + "/robots/graspbox_arm_hand/hand.yaml", robot).styles.empty());
  EXPECT_FALSE(loadSceneFile(res + "/scenes/default.scene.yaml").robotFile.empty());
  EXPECT_GT(loadObject(res + "/objects/vase.object.yaml").mesh.triangleCount(), 100u);
  EXPECT_EQ(loadScenarioFile(res + "/scenarios/planned_grasp.yaml").name, "planned_grasp");
  // 4096 contacts: the list limit itself.
  TempDir dir;
  const std::string contacts = dir.write("many.json",
    "{\"contacts\": [" + repeat("{\"position\": [0, 0, 0.1], \"normal\": [0, 0, 1]}, ", 4095) +
      "{\"position\": [0, 0, 0.1], \"normal\": [0, 0, 1]}]}");
  EXPECT_EQ(loadContactsFile(contacts).contacts.size(), 4096u);
  // A Collada and a glTF file of one triangle, instanced twice.
  const std::string dae = dir.write("two.dae",
    std::string(kDaeHead) + daeGeometry("1") +
      "<library_visual_scenes><visual_scene id=\"s\"><node><instance_geometry url=\"#g\"/>"
      "<instance_geometry url=\"#g\"/></node></visual_scene></library_visual_scenes><scene>"
      "<instance_visual_scene url=\"#s\"/></scene></COLLADA>");
  EXPECT_EQ(prescanMesh(dae, InputLimits{}).triangles, 2u);
  const std::string gl =
    dir.write("two.gltf", gltf("3", "[{\"children\": [1, 2]}, {\"mesh\": 0}, {\"mesh\": 0}]"));
  EXPECT_EQ(prescanMesh(gl, InputLimits{}).triangles, 2u);
}
