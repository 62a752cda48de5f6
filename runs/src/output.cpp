#include "rpb/runs/output.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "rpb/worlds/input.h"

namespace rpb {
namespace {

namespace fs = std::filesystem;

std::string reason() { return std::strerror(errno); }

// `path` made absolute and normal, without a trailing separator.
fs::path normal(const std::string& path) {
  fs::path p = fs::absolute(path).lexically_normal();
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  return p;
}

// The hidden name of a helper beside `target`: .NAME.rpb-KIND.
fs::path beside(const fs::path& target, std::string_view kind) {
  return target.parent_path() / fmt::format(".{}.rpb-{}", target.filename().string(), kind);
}

// Removes the empty folders from `deepest` up to `topmost` (which it must lie in).
void remove_empty_folders(fs::path deepest, const fs::path& topmost) {
  for (std::error_code ec;; deepest = deepest.parent_path()) {
    if (!fs::remove(deepest, ec) || deepest == topmost || !deepest.has_parent_path()) return;
  }
}

// Whether `name` is `prefix` followed by a process id.
bool is_helper(const std::string& name, const std::string& prefix) {
  return name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
         name.find_first_not_of("0123456789", prefix.size()) == std::string::npos;
}

// Whether `name` is a temporary of write_file_atomically: .NAME.rpb-tmp-PID-N.
bool is_temporary(const std::string& name) {
  constexpr std::string_view kTag = ".rpb-tmp-";
  const auto tag = name.rfind(kTag);
  if (name.empty() || name[0] != '.' || tag == std::string::npos || tag == 0) return false;
  const std::string pid_n = name.substr(tag + kTag.size());
  const auto dash = pid_n.find('-');
  return dash != std::string::npos && is_helper(pid_n.substr(0, dash), "") &&
         is_helper(pid_n.substr(dash), "-");
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  static std::atomic<unsigned> counter{0};
  const std::string name = quote_path(path);
  const fs::path p(path);
  if (p.filename().empty()) throw std::runtime_error(fmt::format("cannot write '{}': not a file name", name));
  std::error_code ec;
  if (fs::is_directory(p, ec))
    throw std::runtime_error(fmt::format("cannot write '{}': it is a directory", name));
  const fs::path parent = p.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw std::runtime_error(
        fmt::format("cannot write '{}': folder '{}' does not exist", name, quote_path(parent.string())));
  const fs::path temporary =
      parent / fmt::format(".{}.rpb-tmp-{}-{}", p.filename().string(), ::getpid(), counter.fetch_add(1));
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot write '{}': {}", name, reason()));
  const auto fail = [&](const std::string& why) {
    ::unlink(temporary.c_str());
    return std::runtime_error(fmt::format("cannot write '{}': {}", name, why));
  };
  for (std::size_t done = 0; done < text.size();) {
    const ::ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = reason();
      ::close(fd);
      throw fail(why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw fail(reason());
  if (::rename(temporary.c_str(), p.c_str()) != 0) throw fail(reason());
}

void write_output(const std::string& path, const std::string& text) {
  if (path.empty())
    std::cout << text;
  else
    write_file_atomically(path, text);
}

FolderLock::FolderLock(const std::string& folder) {
  const fs::path target = normal(folder);
  path_ = beside(target, "lock").string();
  const std::string name = quote_path(folder);
  // The holder removes the lock file when it is done; a file removed between our open and our
  // flock is not the lock any more, so open it again.
  for (int attempt = 0; attempt < 16; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0) throw std::runtime_error(fmt::format("cannot lock '{}': {}", name, reason()));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const bool busy = errno == EWOULDBLOCK;
      const std::string why = reason();
      // The holder writes its process id right after taking the lock: give it a moment.
      char pid[24] = {};
      ::ssize_t n = 0;
      for (int look = 0; busy && n <= 0 && look < 20; ++look) {
        if (look > 0) ::usleep(1000);
        n = ::pread(fd_, pid, sizeof pid - 1, 0);
      }
      ::close(fd_);
      fd_ = -1;
      if (!busy) throw std::runtime_error(fmt::format("cannot lock '{}': {}", name, why));
      const std::string holder(pid, static_cast<std::size_t>(std::max<::ssize_t>(n, 0)));
      throw std::runtime_error(
          fmt::format("'{}' is in use by another rpb{}; wait for it to finish or choose another folder", name,
                      holder.empty() ? "" : fmt::format(" (process {})", excerpt(holder))));
    }
    struct stat held {
    }, named{};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev) {
      const std::string pid = std::to_string(::getpid());
      if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
        // The process id only improves another process's message; the lock holds without it.
      }
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw std::runtime_error(fmt::format("cannot lock '{}': the lock file keeps changing", name));
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still holding the lock, so no one holds a removed file
  ::close(fd_);
}

void remove_temporaries(const std::string& folder) {
  std::vector<fs::path> found;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file() && is_temporary(entry.path().filename().string()))
      found.push_back(entry.path());
  for (const fs::path& p : found) fs::remove(p);
}

void create_parent_folders(const std::string& folder) {
  fs::create_directories(normal(folder).parent_path());
}

std::string output_folder_problem(const std::string& target) {
  const fs::path t = normal(target);
  const std::string name = quote_path(target);
  if (target.empty() || !t.has_parent_path() || t == t.root_path() || t.filename() == "." ||
      t.filename() == "..")
    return fmt::format("cannot use '{}' as an output folder", name);
  std::error_code ec;
  if (fs::exists(t, ec) && !fs::is_directory(t, ec)) return fmt::format("'{}' is a file, not a folder", name);
  return {};
}

OutputFolder::OutputFolder(const std::string& target) {
  if (const std::string problem = output_folder_problem(target); !problem.empty())
    throw std::runtime_error(problem);
  const fs::path t = normal(target);
  const std::string name = quote_path(target);
  target_ = t.string();
  std::error_code ec;
  fs::path missing;
  for (fs::path p = t.parent_path(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing = p;
    if (p == p.root_path()) break;
  }
  if (!missing.empty()) {
    fs::create_directories(t.parent_path(), ec);
    if (ec)
      throw std::runtime_error(
          fmt::format("cannot create '{}': {}", quote_path(t.parent_path().string()), ec.message()));
    created_parent_ = missing.string();
  }
  try {
    lock_ = std::make_unique<FolderLock>(target);
    // Under the lock: clear what killed commands left. A kill between the two renames of a
    // swap without RENAME_EXCHANGE leaves the old folder aside and none in place: restore it.
    const std::string stem = fmt::format(".{}.rpb-", t.filename().string());
    for (const auto& entry : fs::directory_iterator(t.parent_path())) {
      const std::string n = entry.path().filename().string();
      if (is_helper(n, stem + "old-") && !fs::exists(t)) {
        fs::rename(entry.path(), t);
      } else if (is_helper(n, stem + "old-") || is_helper(n, stem + "new-")) {
        fs::remove_all(entry.path());
      }
    }
    staging_ = beside(t, fmt::format("new-{}", ::getpid())).string();
    fs::create_directory(staging_);
  } catch (const fs::filesystem_error& e) {
    lock_.reset();
    if (!created_parent_.empty()) remove_empty_folders(t.parent_path(), created_parent_);
    throw std::runtime_error(fmt::format("cannot prepare '{}': {}", name, e.code().message()));
  } catch (...) {
    lock_.reset();
    if (!created_parent_.empty()) remove_empty_folders(t.parent_path(), created_parent_);
    throw;
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  if (!committed_ && !staging_.empty()) fs::remove_all(staging_, ec);
  lock_.reset();
  if (!committed_ && !created_parent_.empty())
    remove_empty_folders(fs::path(target_).parent_path(), created_parent_);
}

void OutputFolder::commit() {
  const fs::path t(target_);
  const std::string name = quote_path(target_);
  std::error_code ec;
  if (!fs::exists(t, ec)) {
    if (::rename(staging_.c_str(), target_.c_str()) != 0)
      throw std::runtime_error(fmt::format("cannot move the new folder into '{}': {}", name, reason()));
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(staging_, ec);  // now the old folder; a leftover is cleared by the next command
  } else {
    // No RENAME_EXCHANGE on this file system: move the old folder aside, then the new one in.
    const std::string old = beside(t, fmt::format("old-{}", ::getpid())).string();
    if (::rename(target_.c_str(), old.c_str()) != 0)
      throw std::runtime_error(fmt::format("cannot replace '{}': {}", name, reason()));
    if (::rename(staging_.c_str(), target_.c_str()) != 0) {
      const std::string why = reason();
      ::rename(old.c_str(), target_.c_str());
      throw std::runtime_error(fmt::format("cannot replace '{}': {}", name, why));
    }
    fs::remove_all(old, ec);
  }
  committed_ = true;
}

}  // namespace rpb
