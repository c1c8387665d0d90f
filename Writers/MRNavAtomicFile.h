// How MRNav writers keep a failure from leaving a half-written file: the
// data goes to a hidden sibling first and is renamed over the target only
// when complete (a rename within one folder is atomic on POSIX).
#ifndef MRNavAtomicFile_h
#define MRNavAtomicFile_h

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

namespace mrnav {

/// A hidden sibling that keeps the extension, so that format detection by
/// extension (NIfTI compression) sees the real one.
inline std::string TemporaryPath(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return folder + ".partial-" + std::to_string(::getpid()) + "-" + name;
}

/// Writes `text` to `path` through a temporary sibling; false (and no file
/// left behind) when it cannot be written completely.
inline bool WriteTextAtomically(const std::string& path, const std::string& text)
{
  const std::string partial = TemporaryPath(path);
  {
    std::ofstream file(partial, std::ios::binary | std::ios::trunc);
    file << text;
    file.flush();
    if (!file) {
      file.close();
      std::remove(partial.c_str());
      return false;
    }
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    return false;
  }
  return true;
}

} // namespace mrnav

#endif
