// Saves that survive a kill. A child process saves a new version of a hand file or a scene file and
// is killed (SIGKILL) after a random delay; afterwards the file must be exactly the old text or
// exactly the new text, and load. Then a full disk: on a tiny tmpfs filled up, a save fails with
// ENOSPC, keeps the old file and leaves no temporary file; and, without any mount, a file size
// limit (RLIMIT_FSIZE, EFBIG) that cuts a write short goes through the same failure path.
#include "TestSupport.h"
#include "hand/HandDescription.h"
#include "io/HandFile.h"
#include "io/SceneFile.h"
#include "io/UrdfLoader.h"
#include "util/AtomicFile.h"
#include "util/Error.h"
#include "util/Random.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <map>
#include <sched.h>
#include <sstream>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace graspbox;
namespace fs = std::filesystem;

namespace
{

constexpr int kRounds = 200; // kills; each is followed by a check of both files

std::string readText(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The temporaries of `file` in its folder: FILE.tmp-XXXXXX (the documented naming).
std::vector<std::string> tempFilesOf(const std::string& file)
{
  std::vector<std::string> out;
  const std::string prefix = fs::path(file).filename().string() + ".tmp-";
  for (const auto& e : fs::directory_iterator(fs::path(file).parent_path()))
    if (e.path().filename().string().rfind(prefix, 0) == 0)
      out.push_back(e.path().string());
  return out;
}

const RobotModel& builtinRobot()
{
  static const RobotModel robot =
    loadUrdf(test::resources() + "/robots/graspbox_arm_hand/arm_hand.urdf");
  return robot;
}

HandDescription builtinHand()
{
  return loadHandFile(test::resources() + "/robots/graspbox_arm_hand/hand.yaml", builtinRobot());
}

/// The built-in hand with other values and many more (real, valid) styles: copies of the built-in
/// ones under new ids, so that writing it takes many pages and a kill can land in the middle.
HandDescription biggerHand(const HandDescription& base, int copies)
{
  HandDescription h = base;
  h.styles[0].m_max *= 1.5;
  h.styles[0].grc.edges.x() += 0.01;
  for (int k = 1; k <= copies; ++k)
    for (const GraspStyle& s : base.styles)
    {
      GraspStyle c = s;
      c.id = s.id + 1000 * k;
      c.name = s.name + " (variant " + std::to_string(k) + ")";
      c.m_max = s.m_max * (1.0 + 0.01 * k);
      h.styles.push_back(c);
    }
  return h;
}

bool sameScene(const SceneDescription& a, const SceneDescription& b)
{
  return a.robotFile == b.robotFile && a.handFile == b.handFile &&
    a.environmentFiles == b.environmentFiles && a.objectFile == b.objectFile &&
    a.initialPosture == b.initialPosture && a.supportLink == b.supportLink &&
    a.supportSpot == b.supportSpot;
}

SceneDescription sceneFromResources(const char* name)
{
  return loadSceneFile(test::resources() + "/scenes/" + name);
}

/// One file under the kill test: how to write each version and how to check a load.
struct SavedFile
{
  std::string file;
  std::function<void(const std::string&)> saveOld, saveNew;
  /// Loads the file; true when it equals the old version's description, false for the new one's
  /// (a load that equals neither is a test failure).
  std::function<bool(const std::string&)> loadsAsOld;
  std::string oldText, newText; ///< exactly what saveOld and saveNew write
};

struct KillTally
{
  int checks = 0;      ///< files checked after a kill
  int oldKept = 0;     ///< the file was the old version
  int newWritten = 0;  ///< the file was the new version (killed after the rename, or finished)
  int tempLeft = 0;    ///< the kill left a temporary file of this file
  int partialTemp = 0; ///< ... holding a part of the new text (killed while writing)
};

/// Forks a child that runs `save` and exits: 0 when it returned, 1 when it threw.
pid_t forkSaver(const std::function<void()>& save)
{
  const pid_t pid = ::fork();
  if (pid == 0)
  {
    int code = 0;
    try
    {
      save();
    }
    catch (...)
    {
      code = 1;
    }
    ::_exit(code);
  }
  return pid;
}

/// The child's work: the new version of every file, one after the other.
void saveAllNew(const std::vector<SavedFile>& files)
{
  for (const SavedFile& f : files)
    f.saveNew(f.file);
}

/// The time from fork to reaping of a child that completes its saves (median of 5).
double measureSaveSeconds(const std::vector<SavedFile>& files)
{
  std::vector<double> t;
  for (int i = 0; i < 5; ++i)
  {
    for (const SavedFile& f : files)
      f.saveOld(f.file);
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = forkSaver([&] { saveAllNew(files); });
    int status = 0;
    ::waitpid(pid, &status, 0);
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "an unkilled save failed";
  }
  std::sort(t.begin(), t.end());
  return t[2];
}

/// Checks one file after a kill: exactly the old or the new text, loading as that version, at most
/// the killed child's one temporary beside it. Returns whether it is the new version.
bool checkAfterKill(const SavedFile& f, bool killed, int round, KillTally& tally)
{
  const std::string text = readText(f.file);
  const bool isOld = text == f.oldText;
  const bool isNew = text == f.newText;
  ++tally.checks;
  if (!isOld && !isNew)
  {
    ADD_FAILURE() << "round " << round << ": " << f.file << " is " << text.size()
                  << " bytes, neither the old (" << f.oldText.size() << ") nor the new version ("
                  << f.newText.size() << ")";
    return false;
  }
  try
  {
    EXPECT_EQ(f.loadsAsOld(f.file), isOld) << "round " << round << ": " << f.file;
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE() << "round " << round << ": " << e.what();
  }
  const std::vector<std::string> temps = tempFilesOf(f.file);
  EXPECT_LE(temps.size(), killed ? 1u : 0u) << "round " << round << ": " << f.file;
  tally.oldKept += isOld;
  tally.newWritten += isNew;
  tally.tempLeft += !temps.empty();
  if (!temps.empty())
  {
    const std::string partial = readText(temps.front());
    tally.partialTemp += !partial.empty() && partial.size() < f.newText.size() &&
      f.newText.compare(0, partial.size(), partial) == 0;
  }
  return isNew;
}

/// The kill test proper: kRounds children each save the new version of every file in turn and are
/// killed after a delay drawn from a seeded generator over [0, 1.2 x the time of a complete run],
/// so that kills land before, during and after each save. Returns a tally per file.
std::vector<KillTally> killSavesAtRandomMoments(std::vector<SavedFile>& files, std::uint64_t seed)
{
  for (SavedFile& f : files)
  {
    f.saveNew(f.file);
    f.newText = readText(f.file);
    f.saveOld(f.file);
    f.oldText = readText(f.file);
    EXPECT_NE(f.oldText, f.newText);
  }
  const double runSeconds = measureSaveSeconds(files);
  Random rng(seed);
  std::vector<KillTally> tally(files.size());
  int finished = 0;
  for (int round = 0; round < kRounds; ++round)
  {
    // The parent's own saves restore the old versions and remove the killed child's leftovers.
    for (const SavedFile& f : files)
    {
      f.saveOld(f.file);
      EXPECT_EQ(readText(f.file), f.oldText);
      EXPECT_TRUE(tempFilesOf(f.file).empty()) << "a leftover temporary survived the next save";
    }
    const double delay = rng.uniform(0.0, 1.2 * runSeconds);
    const pid_t pid = forkSaver([&] { saveAllNew(files); });
    if (pid < 0)
    {
      ADD_FAILURE() << "fork: " << std::strerror(errno);
      break;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const bool killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    if (!killed)
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "round " << round;
    finished += !killed;
    bool earlierIsNew = true; // the child saves in order: a later file is new only after this
    for (std::size_t i = 0; i < files.size(); ++i)
    {
      const bool isNew = checkAfterKill(files[i], killed, round, tally[i]);
      EXPECT_TRUE(earlierIsNew || !isNew) << "round " << round << ": " << files[i].file
                                          << " is new although the save before it was not done";
      earlierIsNew = isNew;
    }
  }
  std::printf("%d kills after 0 to %.0f ms (a complete run of the child: %.1f ms; %d runs had "
              "finished first)\n",
    kRounds, 1.2e3 * runSeconds, 1e3 * runSeconds, finished);
  for (std::size_t i = 0; i < files.size(); ++i)
    std::printf("  %s (%zu bytes new): %d checks, %d old, %d new; %d kills left a temporary file, "
                "%d of them a part of the new text\n",
      fs::path(files[i].file).filename().c_str(), files[i].newText.size(), tally[i].checks,
      tally[i].oldKept, tally[i].newWritten, tally[i].tempLeft, tally[i].partialTemp);
  return tally;
}

} // namespace

// One child saves a new hand file, then a new scene file; it is killed at a random moment, 200
// times. Each time both files are checked. The split between old and new depends on the machine's
// speed and is printed, not asserted.
TEST(AtomicSave, AKilledSaveLeavesTheOldOrTheNewFileComplete)
{
  test::TempDir dir;
  const HandDescription oldHand = builtinHand();
  const HandDescription newHand = biggerHand(oldHand, 3);
  const SceneDescription oldScene = sceneFromResources("default.scene.yaml");
  SceneDescription newScene = sceneFromResources("table_edge.scene.yaml");
  newScene.initialPosture["r_elbow_yaw"] = 0.3;
  newScene.environmentFiles.push_back(newScene.environmentFiles.front());
  newScene.supportSpot = Eigen::Vector2d(0.45, -0.28);
  ASSERT_FALSE(sameScene(oldScene, newScene));

  std::vector<SavedFile> files(2);
  files[0].file = dir.path("hand.yaml");
  files[0].saveOld = [&](const std::string& f) { saveHandFile(oldHand, f); };
  files[0].saveNew = [&](const std::string& f) { saveHandFile(newHand, f); };
  files[0].loadsAsOld = [&](const std::string& f)
  {
    const HandDescription h = loadHandFile(f, builtinRobot());
    EXPECT_TRUE(h.styles == oldHand.styles || h.styles == newHand.styles) << "neither version";
    return h.styles == oldHand.styles;
  };
  files[1].file = dir.path("my.scene.yaml");
  files[1].saveOld = [&](const std::string& f) { saveSceneFile(oldScene, f); };
  files[1].saveNew = [&](const std::string& f) { saveSceneFile(newScene, f); };
  files[1].loadsAsOld = [&](const std::string& f)
  {
    const SceneDescription s = loadSceneFile(f);
    EXPECT_TRUE(sameScene(s, oldScene) || sameScene(s, newScene)) << "neither version";
    return sameScene(s, oldScene);
  };

  const std::vector<KillTally> t = killSavesAtRandomMoments(files, 12);
  for (const KillTally& k : t)
  {
    EXPECT_EQ(k.checks, kRounds);
    EXPECT_EQ(k.oldKept + k.newWritten, kRounds);
  }
}

TEST(AtomicSave, ALeftoverTemporaryIsRemovedByTheNextSaveButALockedOneIsNot)
{
  test::TempDir dir;
  const std::string file = dir.write("notes.txt", "old\n");
  // what a killed save leaves: a temporary nobody holds
  dir.write("notes.txt.tmp-AbC123", "half of a new");
  // a temporary another writer is still writing: locked
  const std::string busy = dir.write("notes.txt.tmp-XyZ789", "being written");
  const int fd = ::open(busy.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  // names that only look alike are not touched
  dir.write("notes.txt.tmp-short", "x");
  dir.write("other.txt.tmp-AbC123", "x");

  writeFileAtomically(file, "new\n");
  EXPECT_EQ(readText(file), "new\n");
  EXPECT_FALSE(fs::exists(dir.path("notes.txt.tmp-AbC123")));
  EXPECT_TRUE(fs::exists(busy));
  EXPECT_TRUE(fs::exists(dir.path("notes.txt.tmp-short")));
  EXPECT_TRUE(fs::exists(dir.path("other.txt.tmp-AbC123")));
  ::close(fd); // the writer is gone: the next save removes its temporary too
  writeFileAtomically(file, "newer\n");
  EXPECT_FALSE(fs::exists(busy));
  EXPECT_EQ(readText(file), "newer\n");
}

TEST(AtomicSave, KeepsThePermissionsOfTheOldFile)
{
  test::TempDir dir;
  const std::string file = dir.write("a.txt", "old");
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  writeFileAtomically(file, "new");
  EXPECT_EQ(fs::status(file).permissions(),
    fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  writeFileAtomically(dir.path("fresh.txt"), "x");
  EXPECT_EQ(fs::status(dir.path("fresh.txt")).permissions(),
    fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
      fs::perms::others_read);
}

// ------------------------------------------------------------------------------------ full disk

namespace
{

/// What a child reports through a pipe: key=value lines, then its exit code.
struct ChildReport
{
  int exitCode = -1;
  std::map<std::string, std::string> values;
};

using Report = std::function<void(const std::string&, const std::string&)>;

/// Runs `body` in a forked child; `body` reports with the function it is given and returns the exit
/// code (an exception is reported as "exception" and exit code 2).
ChildReport runInChild(const std::function<int(const Report&)>& body)
{
  int fds[2];
  if (::pipe(fds) != 0)
    return {};
  const pid_t pid = ::fork();
  if (pid == 0)
  {
    ::close(fds[0]);
    const Report report = [&](const std::string& key, const std::string& value)
    {
      std::string line = key + "=" + value;
      std::replace(line.begin(), line.end(), '\n', '|'); // one line each (messages are one line)
      line += '\n';
      for (std::size_t done = 0; done < line.size();)
      {
        const ssize_t n = ::write(fds[1], line.data() + done, line.size() - done);
        if (n <= 0 && errno != EINTR)
          break;
        done += n > 0 ? static_cast<std::size_t>(n) : 0;
      }
    };
    int code = 2;
    try
    {
      code = body(report);
    }
    catch (const std::exception& e)
    {
      report("exception", e.what());
    }
    ::_exit(code);
  }
  ::close(fds[1]);
  std::string all;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;)
    if (n > 0)
      all.append(buf, static_cast<std::size_t>(n));
    else if (errno != EINTR)
      break;
  ::close(fds[0]);
  ChildReport r;
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::istringstream lines(all);
  for (std::string line; std::getline(lines, line);)
  {
    const auto eq = line.find('=');
    if (eq != std::string::npos)
      r.values[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return r;
}

bool writeTextFile(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
  return static_cast<bool>(out.flush());
}

/// Gives this process a mount namespace of its own (as root; otherwise inside a new user namespace
/// that maps the caller to root) and mounts a tmpfs of `bytes` on `dir`. "" or the reason it
/// failed.
std::string mountTinyTmpfs(const std::string& dir, std::size_t bytes)
{
  const uid_t uid = ::getuid();
  const gid_t gid = ::getgid();
  std::string how;
  if (::unshare(CLONE_NEWNS) != 0)
  {
    how = std::string("unshare(CLONE_NEWNS): ") + std::strerror(errno);
    if (::unshare(CLONE_NEWUSER | CLONE_NEWNS) != 0)
      return how + "; unshare(CLONE_NEWUSER | CLONE_NEWNS): " + std::strerror(errno);
    if (!writeTextFile("/proc/self/setgroups", "deny") ||
      !writeTextFile("/proc/self/uid_map", "0 " + std::to_string(uid) + " 1") ||
      !writeTextFile("/proc/self/gid_map", "0 " + std::to_string(gid) + " 1"))
      return how + "; cannot map the user in the new user namespace";
  }
  // Private, so that nothing mounted here shows outside this process.
  if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
    return std::string("making / private: ") + std::strerror(errno);
  const std::string options = "size=" + std::to_string(bytes);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) != 0)
    return std::string("mount tmpfs: ") + std::strerror(errno);
  return "";
}

/// Appends to `file` until the filesystem is full; the errno that stopped it.
int fillUp(const std::string& file)
{
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0)
    return errno;
  const std::string chunk(64 * 1024, 'f');
  int err = 0;
  while (err == 0)
  {
    const ssize_t n = ::write(fd, chunk.data(), chunk.size());
    if (n < 0 && errno != EINTR)
      err = errno;
    else if (n == 0)
      err = ENOSPC;
  }
  ::close(fd);
  return err;
}

/// Saves, expecting a failure; reports its message under `key` ("no error" when none).
void saveExpectingFailure(
  const Report& report, const std::string& key, const std::function<void()>& save)
{
  try
  {
    save();
    report(key, "no error");
  }
  catch (const Error& e)
  {
    report(key, e.what());
  }
}

void expectFailureNamesFileAndReason(
  const ChildReport& r, const std::string& key, const std::string& file, int err)
{
  ASSERT_TRUE(r.values.count(key)) << key << " not reported";
  const std::string& what = r.values.at(key);
  EXPECT_NE(what.find(file + ": cannot write: "), std::string::npos) << what;
  EXPECT_NE(what.find(std::strerror(err)), std::string::npos) << what;
  EXPECT_NE(what.find("(the old file is kept)"), std::string::npos) << what;
  EXPECT_EQ(what.find('|'), std::string::npos) << "more than one line: " << what;
}

} // namespace

// ENOSPC, a real full disk: a tmpfs of 256 KiB is filled up, then saves must fail and keep the old
// hand and scene files. The hand save first gets 16 KiB of room (a write cut short, then ENOSPC).
TEST(AtomicSave, DiskFullKeepsTheOldFilesAndReportsENOSPC)
{
  test::TempDir dir;
  const std::string mnt = dir.path("tiny");
  fs::create_directories(mnt);
  const std::string hand = mnt + "/hand.yaml";
  const std::string scene = mnt + "/my.scene.yaml";
  const HandDescription oldHand = builtinHand();
  const HandDescription newHand = biggerHand(oldHand, 20);
  const SceneDescription oldScene = sceneFromResources("default.scene.yaml");
  const SceneDescription newScene = sceneFromResources("table_edge.scene.yaml");

  const ChildReport r = runInChild(
    [&](const Report& report)
    {
      if (const std::string why = mountTinyTmpfs(mnt, 256 * 1024); !why.empty())
      {
        report("skip", why);
        return 77;
      }
      saveHandFile(oldHand, hand);
      saveSceneFile(oldScene, scene);
      const std::string oldHandText = readText(hand), oldSceneText = readText(scene);
      const std::string filler = mnt + "/filler";
      report("fill", std::strerror(fillUp(filler)));
      fs::resize_file(filler, fs::file_size(filler) - 16 * 1024);
      saveExpectingFailure(report, "hand error", [&] { saveHandFile(newHand, hand); });
      report("fill again", std::strerror(fillUp(filler)));
      saveExpectingFailure(report, "scene error", [&] { saveSceneFile(newScene, scene); });
      report("hand kept", readText(hand) == oldHandText ? "yes" : "no");
      report("scene kept", readText(scene) == oldSceneText ? "yes" : "no");
      report(
        "hand loads", loadHandFile(hand, builtinRobot()).styles == oldHand.styles ? "yes" : "no");
      report("scene loads", sameScene(loadSceneFile(scene), oldScene) ? "yes" : "no");
      report("temporaries", std::to_string(tempFilesOf(hand).size() + tempFilesOf(scene).size()));
      // With room again the same saves succeed: it was the space.
      fs::remove(filler);
      saveHandFile(newHand, hand);
      saveSceneFile(newScene, scene);
      report("after freeing",
        loadHandFile(hand, builtinRobot()).styles == newHand.styles &&
            sameScene(loadSceneFile(scene), newScene)
          ? "saved"
          : "wrong content");
      return 0;
    });
  if (r.exitCode == 77)
    GTEST_SKIP() << "no tmpfs can be mounted here (" << r.values.at("skip")
                 << "); EFBIG below exercises the same failure path";
  ASSERT_EQ(r.exitCode, 0) << (r.values.count("exception") ? r.values.at("exception") : "");
  EXPECT_EQ(r.values.at("fill"), std::strerror(ENOSPC));
  EXPECT_EQ(r.values.at("fill again"), std::strerror(ENOSPC));
  expectFailureNamesFileAndReason(r, "hand error", hand, ENOSPC);
  expectFailureNamesFileAndReason(r, "scene error", scene, ENOSPC);
  EXPECT_EQ(r.values.at("hand kept"), "yes");
  EXPECT_EQ(r.values.at("scene kept"), "yes");
  EXPECT_EQ(r.values.at("hand loads"), "yes");
  EXPECT_EQ(r.values.at("scene loads"), "yes");
  EXPECT_EQ(r.values.at("temporaries"), "0");
  EXPECT_EQ(r.values.at("after freeing"), "saved");
}

// EFBIG, no mount needed: a file size limit below the new text's size (SIGXFSZ ignored) cuts the
// write short and then fails it, the way a full disk does.
TEST(AtomicSave, FileSizeLimitKeepsTheOldFileAndReportsEFBIG)
{
  test::TempDir dir;
  const std::string hand = dir.path("hand.yaml");
  const std::string scene = dir.path("my.scene.yaml");
  const HandDescription oldHand = builtinHand();
  const HandDescription newHand = biggerHand(oldHand, 20);
  SceneDescription oldScene = sceneFromResources("default.scene.yaml");
  SceneDescription newScene = sceneFromResources("table_edge.scene.yaml");
  saveHandFile(oldHand, hand);
  saveSceneFile(oldScene, scene);
  const std::string oldHandText = readText(hand), oldSceneText = readText(scene);

  const ChildReport r = runInChild(
    [&](const Report& report)
    {
      std::signal(SIGXFSZ, SIG_IGN);
      const rlim_t limit = 128; // bytes: less than either new text
      const rlimit lim{ limit, limit };
      if (::setrlimit(RLIMIT_FSIZE, &lim) != 0)
        return 3;
      saveExpectingFailure(report, "hand error", [&] { saveHandFile(newHand, hand); });
      saveExpectingFailure(report, "scene error", [&] { saveSceneFile(newScene, scene); });
      return 0;
    });
  ASSERT_EQ(r.exitCode, 0) << (r.values.count("exception") ? r.values.at("exception") : "");
  expectFailureNamesFileAndReason(r, "hand error", hand, EFBIG);
  expectFailureNamesFileAndReason(r, "scene error", scene, EFBIG);
  EXPECT_EQ(readText(hand), oldHandText);
  EXPECT_EQ(readText(scene), oldSceneText);
  EXPECT_TRUE(tempFilesOf(hand).empty());
  EXPECT_TRUE(tempFilesOf(scene).empty());
}
