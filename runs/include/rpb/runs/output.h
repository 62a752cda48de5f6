// Outputs that are never left half-written, never mixed and never lost.
//
// - write_file_atomically: a file is written under a temporary name beside its target and renamed
//   over it only once complete, so an interrupted or failed command leaves the existing file as
//   it was (a kill -9 can leave a hidden `.NAME.rpb-tmp-PID-N` beside it, never a partial NAME;
//   remove_temporaries clears those of a folder).
// - FolderLock: an exclusive lock on an output folder (flock on `.NAME.rpb-lock` beside it), so
//   that a second command on the same folder fails at once with a clear line. The kernel drops
//   the lock of a killed process, so a stale lock file never blocks.
// - OutputFolder: a folder built whole beside its final place (`.NAME.rpb-new-PID`) under the
//   lock, then swapped in with one atomic rename (renameat2 RENAME_EXCHANGE where an old folder
//   is replaced). A kill at any moment leaves either the old complete folder or the new complete
//   one; the next command on the folder clears what a killed one left.
// Every failure is a std::runtime_error with a one-line message naming the path.
#pragma once

#include <memory>
#include <string>

namespace rpb {

/// Writes `text` to `path` atomically; throws std::runtime_error with a one-line message.
void write_file_atomically(const std::string& path, const std::string& text);

/// Removes the hidden temporaries that killed writers left in `folder` and the folders in it
/// (`.NAME.rpb-tmp-PID-N`, see write_file_atomically); call it while holding the folder's lock.
void remove_temporaries(const std::string& folder);

/// Creates the missing folders above the output folder `folder`, so that it can be locked.
void create_parent_folders(const std::string& folder);

/// Why `target` cannot be an output folder (the root, ".", a file), or empty.
std::string output_folder_problem(const std::string& target);

/// An exclusive lock on an output folder, held until destruction.
class FolderLock {
 public:
  /// Takes the lock on `folder` (whose parent must exist); throws std::runtime_error
  /// "'DIR' is in use by another rpb (process N)" when another process holds it.
  explicit FolderLock(const std::string& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

/// A folder under construction beside `target`, swapped in whole by commit().
class OutputFolder {
 public:
  /// Creates `target`'s missing parent folders, takes the lock on `target`, clears what killed
  /// commands left (restoring an old folder a kill left aside) and creates the staging folder.
  explicit OutputFolder(const std::string& target);
  /// Without commit(): removes the staging folder and the parent folders it created.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The folder to write into.
  const std::string& staging() const { return staging_; }
  /// Replaces `target` (if any) by the staging folder in one atomic step.
  void commit();

 private:
  std::string target_, staging_;
  std::string created_parent_;  // the topmost parent folder this object created, if any
  std::unique_ptr<FolderLock> lock_;
  bool committed_ = false;
};

/// Prints `text` on stdout when `path` is empty, else writes it to `path` atomically.
void write_output(const std::string& path, const std::string& text);

}  // namespace rpb
