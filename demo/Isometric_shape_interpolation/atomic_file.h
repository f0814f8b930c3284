// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_ATOMIC_FILE_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_ATOMIC_FILE_H

// Output files of the tool: checked for writability before any computation, written under a
// temporary name in the same directory and renamed into place, so that a failed or
// interrupted run never leaves a partial file under the final name.

#include "command_line.h" // Usage_error

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

namespace ISI_tool {

/// A failure while writing an output that passed the checks (disk full, removed directory).
struct Write_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// The lower-case extension of the file name of `path` without the dot ("" if none).
inline std::string extension_of(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash) || dot + 1 == path.size()) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// The directory part of `path` ("." if none).
inline std::string directory_of(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  if(slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

inline std::string join_path(const std::string& directory, const std::string& name)
{
  return directory.empty() || directory.back() == '/' ? directory + name : directory + "/" + name;
}

namespace atomic_file_internal {

inline bool is_directory(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0 && S_ISDIR(s.st_mode);
}

inline bool exists(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0;
}

inline void check_writable_directory(const std::string& directory, const std::string& what)
{
  if(!exists(directory)) throw Usage_error(what + ": the directory " + directory + " does not exist");
  if(!is_directory(directory)) throw Usage_error(what + ": " + directory + " is not a directory");
  if(::access(directory.c_str(), W_OK | X_OK) != 0) throw Usage_error(what + ": the directory " + directory + " is not writable");
  // access() answers yes to root for every directory of a writable mount, also where no file
  // can be made (/proc, /sys): only creating one tells. The probe is removed at once.
  const std::string probe = (directory.back() == '/' ? directory : directory + "/") + ".isometric_interpolation-probe-" +
                            std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if(fd < 0)
    throw Usage_error(what + ": cannot create files in the directory " + directory + " (" + std::strerror(errno) + ")");
  ::close(fd);
  ::unlink(probe.c_str());
}

/// The temporary being written, for the signal handler (a fixed buffer: async-signal-safe).
inline char* current_temporary()
{
  static char name[4096] = "";
  return name;
}

extern "C" inline void remove_temporary_and_exit(int signal_number)
{
  if(current_temporary()[0] != '\0') ::unlink(current_temporary());
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

} // namespace atomic_file_internal

/// Checks before any computation that `path` can be written as a file: its directory exists
/// and is writable, and it is not itself a directory. `what` names the option in messages.
/// \throws Usage_error naming the path and the problem
inline void check_output_file(const std::string& path, const std::string& what)
{
  namespace in = atomic_file_internal;
  if(path.empty() || path.back() == '/') throw Usage_error(what + ": '" + path + "' is not a file name");
  if(in::is_directory(path)) throw Usage_error(what + ": " + path + " is a directory, not a file");
  in::check_writable_directory(directory_of(path), what + ": " + path);
  if(in::exists(path) && ::access(path.c_str(), W_OK) != 0) throw Usage_error(what + ": " + path + " is not writable");
}

/// Checks that `directory` exists and is writable, or can be created (its parent does and is).
/// Nothing is created: `make_output_directory()` does it when the first file is written.
inline void check_output_directory(const std::string& directory, const std::string& what)
{
  namespace in = atomic_file_internal;
  if(directory.empty()) throw Usage_error(what + ": the directory name is empty");
  if(in::exists(directory)) { in::check_writable_directory(directory, what); return; }
  std::string trimmed = directory;
  while(trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
  in::check_writable_directory(directory_of(trimmed), what + ": cannot create " + directory);
}

inline void make_output_directory(const std::string& directory)
{
  if(atomic_file_internal::is_directory(directory)) return;
  if(::mkdir(directory.c_str(), 0777) != 0 && !atomic_file_internal::is_directory(directory))
    throw Write_error(directory + ": cannot create the directory (" + std::strerror(errno) + ")");
}

/// Installs handlers so that SIGINT, SIGTERM and SIGHUP remove the temporary being written.
inline void remove_temporaries_on_signals()
{
  for(int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, atomic_file_internal::remove_temporary_and_exit);
}

/// Writes `path` by calling `write(temporary_name)`, which returns false on failure, then
/// renames the temporary to `path`. The temporary lives in the same directory (rename is atomic
/// there) and keeps the extension, since CGAL's writers choose the format from it.
/// \throws Write_error naming `path`; the temporary is removed
template <typename Writer>
void write_atomically(const std::string& path, Writer write)
{
  const std::string ext = extension_of(path);
  const std::string stem = ext.empty() ? path : path.substr(0, path.size() - ext.size() - 1);
  const std::string temporary = stem + ".partial-" + std::to_string(::getpid()) +
                                (ext.empty() ? "" : path.substr(stem.size())); // the dot and the extension as given
  char* pending = atomic_file_internal::current_temporary();
  std::strncpy(pending, temporary.c_str(), 4095);
  pending[4095] = '\0';
  bool is_written = false;
  try {
    is_written = write(temporary);
  } catch(...) {
    std::remove(temporary.c_str());
    pending[0] = '\0';
    throw;
  }
  std::string reason;
  if(!is_written) reason = "the writer failed";
  else if(std::rename(temporary.c_str(), path.c_str()) != 0) reason = std::strerror(errno);
  if(!reason.empty()) {
    std::remove(temporary.c_str());
    pending[0] = '\0';
    throw Write_error(path + ": cannot write the file (" + reason + ")");
  }
  pending[0] = '\0';
}

/// Writes the text `content` to `path` atomically, or to standard output if `path` is "-".
inline void write_text_atomically(const std::string& path, const std::string& content, std::ostream& standard_output)
{
  if(path == "-") { standard_output << content << std::flush; return; }
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << content;
    out.close();
    return bool(out);
  });
}

} // namespace ISI_tool

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_ATOMIC_FILE_H
