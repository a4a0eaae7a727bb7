// Atomic file replacement: write a locked temporary beside the target, flush, rename over it.
#include "util/AtomicFile.h"

#include "util/Error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace graspbox
{

namespace fs = std::filesystem;

namespace
{

constexpr const char* kTempMarker = ".tmp-";
constexpr std::size_t kTempRandomChars = 6; // the XXXXXX of mkostemp

int retryOnEintr(int (*call)(int), int fd)
{
  int r = 0;
  do
    r = call(fd);
  while (r != 0 && errno == EINTR);
  return r;
}

int lockExclusive(int fd)
{
  int r = 0;
  do
    r = ::flock(fd, LOCK_EX);
  while (r != 0 && errno == EINTR);
  return r;
}

/// The temporary file of one write: closed and removed when it goes out of scope unless kept.
class TempFile
{
public:
  TempFile() = default;
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile()
  {
    if (!path_.empty())
      ::unlink(path_.c_str()); // while still locked, so that no cleaner is removing it too
    closeFd();
  }

  /// Creates and locks a new temporary beside `file`; returns 0 or the errno of the failure.
  int create(const std::string& file)
  {
    for (;;)
    {
      std::string name = file + kTempMarker + std::string(kTempRandomChars, 'X');
      std::vector<char> buf(name.begin(), name.end());
      buf.push_back('\0');
      fd_ = ::mkostemp(buf.data(), O_CLOEXEC);
      if (fd_ < 0)
        return errno;
      path_.assign(buf.data());
      if (lockExclusive(fd_) != 0)
        return errno;
      // A cleaner that locked the new file before us has removed it: start again with a new name.
      struct stat mine
      {
      };
      struct stat named
      {
      };
      if (::fstat(fd_, &mine) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        mine.st_dev == named.st_dev && mine.st_ino == named.st_ino)
        return 0;
      closeFd();
      path_.clear(); // not ours any more: do not unlink whatever has the name now
    }
  }

  int fd() const
  {
    return fd_;
  }
  const std::string& path() const
  {
    return path_;
  }
  /// Closes the descriptor, which also ends the lock.
  void close()
  {
    closeFd();
  }
  /// After the rename: the temporary's name is the target's now, so nothing is removed.
  void keep()
  {
    path_.clear();
  }

private:
  void closeFd()
  {
    if (fd_ >= 0)
      ::close(fd_);
    fd_ = -1;
  }
  int fd_ = -1;
  std::string path_;
};

/// Writes all of `text`, continuing short writes and retrying EINTR; 0 or the errno of the failure.
int writeAll(int fd, const std::string& text)
{
  std::size_t done = 0;
  while (done < text.size())
  {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n < 0)
      return errno;
    if (n == 0)
      return ENOSPC; // a regular file that accepts nothing more is full
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

/// Removes the temporaries earlier writes of `file` left behind when they were killed: files named
/// FILE.tmp-XXXXXX that nobody holds locked (a writer's lock ends with its process). Best effort.
void removeStaleTemporaries(const std::string& file)
{
  const fs::path target(file);
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string prefix = target.filename().string() + kTempMarker;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
  {
    const std::string name = it->path().filename().string();
    if (name.size() != prefix.size() + kTempRandomChars || name.compare(0, prefix.size(), prefix))
      continue;
    const std::string path = it->path().string();
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
      continue;
    struct stat st
    {
    };
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && ::flock(fd, LOCK_EX | LOCK_NB) == 0)
      ::unlink(path.c_str());
    ::close(fd);
  }
}

/// Flushes the folder holding `file`, so that a completed rename survives a power loss.
void syncFolder(const std::string& file)
{
  const fs::path dir = fs::path(file).parent_path();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0)
    return;
  retryOnEintr(::fsync, dfd); // failing here loses nothing already written
  ::close(dfd);
}

} // namespace

void writeFileAtomically(const std::string& file, const std::string& text)
{
  struct stat old
  {
  };
  const bool existed = ::lstat(file.c_str(), &old) == 0;
  auto fail = [&](int err)
  {
    throw Error(
      file + ": cannot write: " + std::strerror(err) + (existed ? " (the old file is kept)" : ""));
  };
  removeStaleTemporaries(file);
  TempFile tmp;
  if (const int err = tmp.create(file))
    fail(err);
  if (const int err = writeAll(tmp.fd(), text))
    fail(err);
  // Keep an existing file's permissions; a new file gets rw-r--r-- (mkostemp made it rw-------).
  struct stat current
  {
  };
  const mode_t mode = ::stat(file.c_str(), &current) == 0 ? (current.st_mode & 07777) : 0644;
  if (::fchmod(tmp.fd(), mode) != 0 || retryOnEintr(::fsync, tmp.fd()) != 0)
    fail(errno);
  // Renamed while still open and locked, so that no cleaner takes it for a leftover; the data is on
  // disk already, closing afterwards cannot lose it.
  if (::rename(tmp.path().c_str(), file.c_str()) != 0)
    fail(errno);
  tmp.keep();
  tmp.close();
  syncFolder(file);
}

} // namespace graspbox
