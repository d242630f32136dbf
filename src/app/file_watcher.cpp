#include "og/app/file_watcher.h"

#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "og/core/error.h"

namespace og {

namespace fs = std::filesystem;

namespace {

// What makes a file new: written and closed, moved in (a save by rename), made, deleted; and the
// folder's own end.
constexpr std::uint32_t kFolderEvents =
    IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MOVED_FROM | IN_DELETE_SELF | IN_MOVE_SELF;

}  // namespace

FileWatcher::FileWatcher() : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
  if (fd_ < 0) throw Error(std::string("cannot watch files (inotify): ") + std::strerror(errno));
}

FileWatcher::~FileWatcher() { close(fd_); }

// A folder still needed keeps its watch: the events already queued for it (a save while the
// scene compiled) are still read by the next Changes(). A folder lost stays lost until Changes()
// finds it again, which then counts its files as changed.
void FileWatcher::Watch(const std::vector<std::string>& files) {
  files_ = std::set<std::string>(files.begin(), files.end());
  std::set<std::string> folders;
  for (const std::string& f : files_) folders.insert(fs::path(f).parent_path().string());
  for (auto at = folders_.begin(); at != folders_.end();) {
    if (folders.erase(at->second)) {
      ++at;
      continue;
    }
    inotify_rm_watch(fd_, at->first);
    at = folders_.erase(at);
  }
  for (auto at = lost_.begin(); at != lost_.end();) at = folders.erase(*at) ? std::next(at) : lost_.erase(at);
  for (const std::string& folder : folders) AddFolder(folder);
}

void FileWatcher::AddFolder(const std::string& folder) {
  const int wd = inotify_add_watch(fd_, folder.c_str(), kFolderEvents | IN_ONLYDIR);
  if (wd < 0) {
    lost_.insert(folder);  // not there (yet): tried again at every Changes()
    return;
  }
  folders_[wd] = folder;
  lost_.erase(folder);
}

// A folder that comes back is watched again, and its files count as changed.
void FileWatcher::RewatchLostFolders() {
  const std::set<std::string> lost = lost_;
  for (const std::string& folder : lost) AddFolder(folder);
}

std::set<std::string> FileWatcher::Changes() {
  std::set<std::string> changed;
  const std::set<std::string> lost = lost_;
  RewatchLostFolders();
  // A file of a folder found again counts whether it is there or not: one deleted meanwhile is
  // found missing by the reader.
  for (const std::string& folder : lost)
    if (!lost_.count(folder))
      for (const std::string& f : files_)
        if (fs::path(f).parent_path() == folder) changed.insert(f);
  alignas(inotify_event) char buffer[16384];
  for (;;) {
    const ssize_t n = read(fd_, buffer, sizeof buffer);
    if (n <= 0) break;  // EAGAIN: nothing more waits
    for (char* at = buffer; at < buffer + n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(at);
      at += sizeof(inotify_event) + e->len;
      // The kernel's queue was full and dropped events, a save among them perhaps: every file
      // counts as changed (the reader compiles once more, or finds a file missing).
      if (e->mask & IN_Q_OVERFLOW) {
        changed.insert(files_.begin(), files_.end());
        continue;
      }
      const auto folder = folders_.find(e->wd);
      if (folder == folders_.end()) continue;
      if (e->mask & (IN_DELETE_SELF | IN_MOVE_SELF | IN_IGNORED)) {
        inotify_rm_watch(fd_, e->wd);
        lost_.insert(folder->second);
        folders_.erase(folder);
        continue;
      }
      // A file made empty and written later says so by IN_CLOSE_WRITE; IN_CREATE alone is not
      // yet a save. A deletion counts: the reader finds the file missing.
      if (e->len == 0 || !(e->mask & (IN_CLOSE_WRITE | IN_MOVED_TO | IN_DELETE | IN_MOVED_FROM))) continue;
      const std::string file = (fs::path(folder->second) / e->name).string();
      if (files_.count(file)) changed.insert(file);
    }
  }
  return changed;
}

std::vector<std::string> FileWatcher::Missing() const {
  std::vector<std::string> missing;
  std::error_code ec;
  for (const std::string& f : files_)
    if (!fs::exists(f, ec)) missing.push_back(f);
  return missing;
}

}  // namespace og
