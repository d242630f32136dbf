/// Settings: og.ini (handbook 7.3) — the output folder, the default picture size, the window's
/// size and position, automatic AllowRestart( ) and the default renderer. Read from og.ini in the
/// working folder, then $XDG_CONFIG_HOME/opengeom/og.ini (~/.config/opengeom/og.ini); a key set
/// in the first wins. Lines are `key = value`; `#` and `;` begin comments; `[sections]` are
/// allowed and ignored. The command line's options override what a file sets.
#pragma once
#include <string>
#include <vector>

namespace og {

struct Settings {
  std::string output_folder = ".";      // output_folder: where files named after a scene go
  std::string picture_size = "1280x720";  // picture_size: og render, run --render, frame, gallery
  std::string window_size = "1200x760";   // window_size: the window's size at start
  std::string window_position = "auto";   // window_position: X,Y of the window, or auto
  bool allow_restart = false;             // allow_restart: every scene as if it called AllowRestart( )
  std::string renderer = "auto";          // renderer: auto, gl or cpu
  /// One setting in effect and where it came from.
  struct Entry {
    std::string key, value;
    std::string source;  // "FILE:LINE", or "default"
  };
  std::vector<Entry> entries;  // every key, in the order above, with where its value came from

  // The files of the working folder and of the configuration folder, read once. Throws og::Error
  // "FILE:LINE: key 'KEY': …" for a malformed file.
  static const Settings& Current();
  // Reads `files` in turn, the first setting a key winning; missing files are skipped.
  static Settings Read(const std::vector<std::string>& files);
  // og.ini of the working folder, then of $XDG_CONFIG_HOME/opengeom (or ~/.config/opengeom).
  static std::vector<std::string> Files();
};

}  // namespace og
