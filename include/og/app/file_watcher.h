/// FileWatcher: tells when files are saved, through inotify. It watches the folders that hold
/// the files, not the files themselves, so that a save by rename (vim, VS Code: write a new file,
/// move it over the old one — IN_MOVED_TO) and a file deleted and made again are seen like a
/// write in place (IN_CLOSE_WRITE); a folder that is itself deleted or moved (IN_DELETE_SELF,
/// IN_MOVE_SELF) is watched again when it comes back.
#pragma once
#include <chrono>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace og {

class FileWatcher {
 public:
  FileWatcher();  // og::Error when inotify is not available
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  // The files to watch from now on (absolute paths), in place of those before. Changes made
  // before the call to files still watched are not lost: the next Changes() gives them.
  void Watch(const std::vector<std::string>& files);
  // Readable when events are waiting (for poll); Changes() reads them.
  int Fd() const { return fd_; }
  // The watched files written, moved into place, made or deleted since the last call (without
  // blocking); a burst of events for one save gives the file once. When the kernel's queue
  // overflowed (events were dropped), every watched file.
  std::set<std::string> Changes();
  // The watched files that do not exist now.
  std::vector<std::string> Missing() const;

 private:
  void AddFolder(const std::string& folder);
  void RewatchLostFolders();

  int fd_ = -1;
  std::set<std::string> files_;
  std::map<int, std::string> folders_;  // watch descriptor → folder
  std::set<std::string> lost_;          // folders whose watch ended (deleted, moved away)
};

}  // namespace og
